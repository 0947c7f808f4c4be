// How a sub-command plugs into the `alidade` executable: each command file
// defines one add_*_command() that creates its CLI11 sub-command, binds the
// options, and sets `action` to the function main() runs after parsing.
// The action returns the process exit status (docs/command-line.md):
// 0 success, 1 bad input, 2 not solvable or not converged, 3 the outputs
// could not be written (the previous ones are kept).
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace alidade::cli {

using Action = std::function<int()>;

enum ExitStatus { kSuccess = 0, kBadInput = 1, kNotSolved = 2, kNotWritten = 3 };

}  // namespace alidade::cli
