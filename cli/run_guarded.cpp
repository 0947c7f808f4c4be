// The errors of a sub-command's step as its exit status; see run_guarded.hpp.
#include "alidade/cli/run_guarded.hpp"

#include "alidade/io/files/output_error.hpp"
#include "alidade/models/input_error.hpp"

#include <fmt/core.h>

#include <exception>

namespace alidade::cli {

int run_guarded(std::string_view command, const std::function<int()>& step,
                std::optional<ExitStatus> other_errors) {
  try {
    return step();
  } catch (const models::InputError& error) {
    fmt::print(stderr, "alidade {}: {}\n", command, error.what());
    return kBadInput;
  } catch (const io::OutputError& error) {
    fmt::print(stderr, "alidade {}: {}\n", command, error.what());
    return kNotWritten;
  } catch (const std::exception& error) {
    if (!other_errors) throw;
    fmt::print(stderr, "alidade {}: {}\n", command, error.what());
    return *other_errors;
  }
}

}  // namespace alidade::cli
