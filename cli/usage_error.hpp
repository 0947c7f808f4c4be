// A malformed command line (docs/command-line.md, "Exit status"): the
// argument parser's message, the usage line of the sub-command that was
// being parsed, and a pointer to --help, on stderr:
//     alidade adjust: project is required
//     Usage: alidade adjust [OPTIONS] project
//     Run with --help for more information.
// and exit status kBadInput. --help and --version are not errors: they
// print on stdout and give kSuccess.
#pragma once

#include <CLI/CLI.hpp>

namespace alidade::cli {

int report_parse_error(const CLI::App& app, const CLI::ParseError& error);

}  // namespace alidade::cli
