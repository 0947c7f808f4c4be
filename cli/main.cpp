// The `alidade` command: sub-commands over the adjustment engine.
// Exit status: 0 success, 1 bad input, 2 not solvable / not converged.
#include "cli/command.hpp"
#include "cli/commands.hpp"
#include "cli/version.hpp"
#include "lsq/memory_policy.hpp"

#include <iostream>
#include <string>

int main(int argc, char** argv) {
  alidade::lsq::keep_freed_memory();
  CLI::App app{"alidade: sparse least-squares adjustment for photogrammetry and geodesy"};
  app.set_version_flag("--version", std::string("alidade ") + alidade::cli::kVersion);
  app.require_subcommand(1);
  alidade::cli::Action action;
  alidade::cli::add_all_commands(app, action);
  CLI11_PARSE(app, argc, argv);
  try {
    return action ? action() : alidade::cli::kSuccess;
  } catch (const std::exception& error) {
    std::cerr << "alidade: " << error.what() << "\n";
    return alidade::cli::kNotSolved;
  }
}
