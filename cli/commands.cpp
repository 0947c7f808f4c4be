// Registers every sub-command of the `alidade` executable. A command lives
// in its own cli/<name>_command.cpp and is added here with one line.
#include "cli/commands.hpp"

namespace alidade::cli {

void add_all_commands(CLI::App& app, Action& action) {
  (void)app;
  (void)action;
}

}  // namespace alidade::cli
