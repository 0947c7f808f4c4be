// Registers every sub-command of the `alidade` executable. A command lives
// in its own cli/<name>_command.cpp and is added here with one line.
#include "cli/commands.hpp"

#include "cli/bal_command.hpp"

namespace alidade::cli {

void add_all_commands(CLI::App& app, Action& action) {
  add_bal_command(app, action);
}

}  // namespace alidade::cli
