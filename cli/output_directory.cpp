// A command's output directory (see output_directory.hpp).
#include "cli/output_directory.hpp"

#include <fmt/core.h>

#include <stdexcept>

namespace alidade::cli {

OutputDirectory::OutputDirectory(std::string command, std::filesystem::path directory)
    : command_(std::move(command)), directory_(std::move(directory)) {}

void OutputDirectory::prepare() {
  set_.emplace(directory_);
  cleanup_.emplace([this](int signal) {
    if (set_->abandon())
      fmt::print(stderr, "alidade {}: interrupted by {}: nothing written, {} is as it was\n",
                 command_, interrupt_name(signal), directory_.string());
  });
}

io::OutputSet& OutputDirectory::set() {
  if (!set_) throw std::logic_error("OutputDirectory::set() before prepare()");
  return *set_;
}

void OutputDirectory::commit() {
  set().commit();
}

}  // namespace alidade::cli
