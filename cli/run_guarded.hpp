// The errors of a sub-command's step as its exit status (cli/command.hpp).
//
// run_guarded(command, step) runs `step` and returns the exit status it
// returns. A models::InputError it throws (bad input: a file, a value, a
// name) is printed on stderr as "alidade COMMAND: message" and gives
// kBadInput. An io::OutputError (an output that cannot be written: its
// file and the system's reason) is printed the same way and gives
// kNotWritten. Any other std::exception gives `other_errors` with the same
// message when that is set, and otherwise passes on to main(), which
// prints "alidade: message" and exits with kNotSolved.
#pragma once

#include "alidade/cli/command.hpp"

#include <functional>
#include <optional>
#include <string_view>

namespace alidade::cli {

int run_guarded(std::string_view command, const std::function<int()>& step,
                std::optional<ExitStatus> other_errors = std::nullopt);

}  // namespace alidade::cli
