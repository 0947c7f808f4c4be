// The list of sub-commands; commands.cpp registers each of them.
#pragma once

#include "alidade/cli/command.hpp"

namespace alidade::cli {

void add_all_commands(CLI::App& app, Action& action);

}  // namespace alidade::cli
