// `alidade check PROJECT.adj`: parses the project, computes the
// approximations and builds the adjustment problem without solving it, and
// prints a summary on stdout (counts of photos, points, observations,
// unknowns, observation components and the redundancy). Exit status 0 when
// the project can be adjusted, 1 (bad input, `file:line: ...` on stderr)
// otherwise. Nothing is written.
#pragma once

#include "alidade/cli/command.hpp"

namespace alidade::cli {

void add_check_command(CLI::App& app, Action& action);

}  // namespace alidade::cli
