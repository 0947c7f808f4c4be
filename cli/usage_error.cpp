// A malformed command line (see usage_error.hpp).
#include "alidade/cli/usage_error.hpp"
#include "alidade/cli/command.hpp"

#include <iostream>
#include <string>

namespace alidade::cli {

int report_parse_error(const CLI::App& app, const CLI::ParseError& error) {
  if (error.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) {
    const_cast<CLI::App&>(app).exit(error);  // --help, --version
    return kSuccess;
  }
  const CLI::App* parsed = &app;
  std::string name = app.get_name();
  for (const CLI::App* command : app.get_subcommands()) {
    parsed = command;
    name += " " + command->get_name();
  }
  std::cerr << name << ": " << error.what() << "\n"
            << CLI::Formatter().make_usage(parsed, name)
            << "Run with --help for more information.\n";
  return kBadInput;
}

}  // namespace alidade::cli
