// The `alidade` command: sub-commands over the adjustment engine.
// Exit status: 0 success, 1 bad input, 2 not solvable / not converged.
#include <CLI/CLI.hpp>

int main(int argc, char** argv) {
  CLI::App app{"alidade: sparse least-squares adjustment for photogrammetry and geodesy"};
  app.set_version_flag("--version", "alidade 0.1.0");
  app.require_subcommand(0, 1);
  CLI11_PARSE(app, argc, argv);
  if (app.get_subcommands().empty()) {
    std::cout << app.help();
    return 0;
  }
  return 0;
}
