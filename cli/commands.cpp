// Registers every sub-command of the `alidade` executable. A command lives
// in its own cli/<name>_command.cpp and is added here with one line.
#include "alidade/cli/commands.hpp"

#include "alidade/cli/adjust_command.hpp"
#include "alidade/cli/bal_command.hpp"
#include "alidade/cli/check_command.hpp"
#include "alidade/cli/compare_command.hpp"
#include "alidade/cli/explain_command.hpp"
#include "alidade/cli/export_command.hpp"
#include "alidade/cli/georeference_command.hpp"
#include "alidade/cli/import_command.hpp"
#include "alidade/cli/simulate_command.hpp"
#include "alidade/cli/test_command.hpp"

namespace alidade::cli {

void add_all_commands(CLI::App& app, Action& action) {
  add_adjust_command(app, action);
  add_bal_command(app, action);
  add_check_command(app, action);
  add_compare_command(app, action);
  add_export_command(app, action);
  add_explain_command(app, action);
  add_georeference_command(app, action);
  add_import_command(app, action);
  add_simulate_command(app, action);
  add_test_command(app, action);
}

}  // namespace alidade::cli
