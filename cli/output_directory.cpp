// A command's output directory (see output_directory.hpp).
#include "alidade/cli/output_directory.hpp"

#include <fmt/core.h>

#include <stdexcept>
#include <thread>

namespace alidade::cli {

OutputDirectory::OutputDirectory(std::string command, std::filesystem::path directory)
    : command_(std::move(command)), directory_(std::move(directory)) {}

// The cleanup is registered before the set's staging directory is made, so
// that a signal at any moment removes it: a cleanup that runs while the set
// is being made waits until it is made (or failed).
void OutputDirectory::prepare() {
  cleanup_.emplace([this](int signal) {
    while (making_.load(std::memory_order_acquire) == Making::running) std::this_thread::yield();
    if (making_.load(std::memory_order_acquire) == Making::done && set_->abandon())
      fmt::print(stderr, "alidade {}: interrupted by {}: nothing written, {} is as it was\n",
                 command_, interrupt_name(signal), directory_.string());
  });
  try {
    set_.emplace(directory_);
  } catch (...) {
    making_.store(Making::failed, std::memory_order_release);
    throw;
  }
  making_.store(Making::done, std::memory_order_release);
}

io::OutputSet& OutputDirectory::set() {
  if (!set_) throw std::logic_error("OutputDirectory::set() before prepare()");
  return *set_;
}

void OutputDirectory::commit() {
  set().commit();
}

}  // namespace alidade::cli
