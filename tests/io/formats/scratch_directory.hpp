// A fresh directory under the system's temporary directory for a test's
// files, removed with the object.
#pragma once

#include <filesystem>
#include <random>
#include <string>

namespace alidade::testing {

class ScratchDirectory {
 public:
  explicit ScratchDirectory(const std::string& stem) {
    std::random_device random;
    path_ = std::filesystem::temp_directory_path() /
            (stem + "-" + std::to_string(random()) + std::to_string(random()));
    std::filesystem::create_directories(path_);
  }
  ~ScratchDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace alidade::testing
