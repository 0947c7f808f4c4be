// The `alidade` command: sub-commands over the adjustment engine.
// Exit status: 0 success, 1 bad input or a malformed command line, 2 not
// solvable / not converged, 3 the outputs could not be written.
#include "alidade/base/memory_policy.hpp"
#include "alidade/base/thread_policy.hpp"
#include "alidade/cli/command.hpp"
#include "alidade/cli/commands.hpp"
#include "alidade/cli/interrupts.hpp"
#include "alidade/cli/usage_error.hpp"
#include "alidade/cli/version.hpp"

#include <iostream>
#include <string>

int main(int argc, char** argv) {
  alidade::cli::handle_interrupts();
  alidade::base::keep_freed_memory();
  alidade::base::set_blas_threads(1);
  CLI::App app{"alidade: sparse least-squares adjustment for photogrammetry and geodesy",
               "alidade"};
  app.set_version_flag("--version", std::string("alidade ") + alidade::cli::kVersion);
  app.require_subcommand(1);
  app.footer(
      "Exit status: 0 success; 1 bad input or a malformed command line; 2 not solved (not\n"
      "converged, rank deficient); 3 the outputs could not be written (the previous ones are\n"
      "kept). An interrupted run (SIGINT, SIGTERM) ends by its signal and writes nothing.\n"
      "Every sub-command takes --help.");
  alidade::cli::Action action;
  alidade::cli::add_all_commands(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return alidade::cli::report_parse_error(app, error);
  }
  try {
    return action ? action() : alidade::cli::kSuccess;
  } catch (const std::exception& error) {
    std::cerr << "alidade: " << error.what() << "\n";
    return alidade::cli::kNotSolved;
  }
}
