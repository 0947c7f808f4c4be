// The one exception type for an output that cannot be written: it names the
// file or directory and the reason the system gave (strerror of errno:
// "No space left on device", "Permission denied", ...), and formats as
//     PATH: cannot be written: REASON
// or, from an output set (output_set.hpp), with what became of the set:
//     PATH: cannot be written: REASON (nothing written, DIR is as it was)
// The command line maps it to its own exit status (docs/command-line.md).
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

namespace alidade::io {

class OutputError : public std::runtime_error {
 public:
  OutputError(std::filesystem::path path, std::string reason, const std::string& note = {})
      : std::runtime_error(path.string() + ": cannot be written: " + reason +
                           (note.empty() ? "" : " (" + note + ")")),
        path_(std::move(path)),
        reason_(std::move(reason)) {}

  const std::filesystem::path& path() const { return path_; }
  const std::string& reason() const { return reason_; }

 private:
  std::filesystem::path path_;
  std::string reason_;
};

// The reason for errno value `error_number`, as the system words it.
inline std::string system_reason(int error_number) {
  return std::generic_category().message(error_number);
}

}  // namespace alidade::io
