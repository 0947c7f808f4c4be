// A command's output directory, written as one set (io/files/output_set.hpp)
// and safe from SIGINT and SIGTERM (cli/interrupts.hpp).
//
// prepare() creates the set: call it once the input is read and before the
// long work, so that an unwritable directory is reported at once (an
// io::OutputError, exit status kNotWritten through run_guarded). From then
// until commit() an interrupt removes the partial set, says
//     alidade COMMAND: interrupted by SIGINT: nothing written, DIR is as it was
// and ends the process by the signal. Destroying an uncommitted directory
// removes the partial set.
#pragma once

#include "alidade/cli/interrupts.hpp"
#include "alidade/io/files/output_set.hpp"

#include <atomic>
#include <filesystem>
#include <optional>
#include <string>

namespace alidade::cli {

class OutputDirectory {
 public:
  OutputDirectory(std::string command, std::filesystem::path directory);

  void prepare();
  io::OutputSet& set();  // after prepare()
  void commit();
  const std::filesystem::path& path() const { return directory_; }

 private:
  std::string command_;
  std::filesystem::path directory_;
  std::optional<io::OutputSet> set_;
  enum class Making { running, done, failed };
  std::atomic<Making> making_{Making::running};  // set_, for the cleanup's thread
  std::optional<InterruptCleanup> cleanup_;      // destroyed before set_
};

}  // namespace alidade::cli
