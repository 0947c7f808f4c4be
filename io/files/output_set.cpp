// A command's output directory replaced as one set (see output_set.hpp).
#include "alidade/io/files/output_set.hpp"
#include "alidade/io/files/atomic_file.hpp"
#include "alidade/io/files/output_error.hpp"

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <string_view>

namespace alidade::io {
namespace fs = std::filesystem;
namespace {

// ".NAME.KIND-" (appended piece by piece: GCC 12 warns falsely on chained operator+).
std::string sibling_prefix(const fs::path& target, std::string_view kind) {
  std::string prefix(".");
  prefix.append(target.filename().string()).append(".").append(kind).append("-");
  return prefix;
}

std::string sibling_name(const fs::path& target, std::string_view kind, long pid) {
  return sibling_prefix(target, kind).append(std::to_string(pid));
}

// The process id of a sibling `.NAME.KIND-PID` of `target`, or 0 when `entry` is not one.
long sibling_pid(const fs::path& target, std::string_view kind, const std::string& entry) {
  const std::string prefix = sibling_prefix(target, kind);
  if (entry.size() <= prefix.size() || entry.compare(0, prefix.size(), prefix) != 0) return 0;
  const std::string digits = entry.substr(prefix.size());
  if (digits.size() > 9 || !std::all_of(digits.begin(), digits.end(), ::isdigit)) return 0;
  return std::stol(digits);
}

bool is_stale(long pid) {
  return pid == ::getpid() || (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH);
}

// Removes the siblings of interrupted runs for `target`; an old set whose
// swap was interrupted between its two renames (DIR missing) is put back.
void remove_leftovers(const fs::path& target) {
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(target.parent_path(), error)) {
    const std::string name = entry.path().filename().string();
    const long partial = sibling_pid(target, "partial", name);
    const long old = sibling_pid(target, "old", name);
    if (partial != 0 && is_stale(partial)) fs::remove_all(entry.path(), error);
    if (old == 0 || !is_stale(old)) continue;
    if (fs::exists(fs::symlink_status(target)))
      fs::remove_all(entry.path(), error);
    else
      fs::rename(entry.path(), target, error);
  }
}

bool is_temporary_of(const std::string& name, const fs::path& set) {
  return name.size() > 5 && name.front() == '.' && name.ends_with(".tmp") &&
         fs::exists(set / name.substr(1, name.size() - 5));
}

// Links every entry of `from` that `to` does not hold into `to` (hard links,
// directories recreated, copies where a link is refused).
void carry_over(const fs::path& from, const fs::path& to) {
  for (const auto& entry : fs::directory_iterator(from)) {
    const std::string name = entry.path().filename().string();
    const fs::path destination = to / name;
    if (fs::exists(fs::symlink_status(destination)) || is_temporary_of(name, to)) continue;
    const fs::file_status status = entry.symlink_status();
    if (fs::is_directory(status)) {
      fs::create_directory(destination);
      carry_over(entry.path(), destination);
    } else if (fs::is_symlink(status)) {
      fs::copy_symlink(entry.path(), destination);
    } else {
      std::error_code refused;
      fs::create_hard_link(entry.path(), destination, refused);
      if (refused) fs::copy_file(entry.path(), destination);
    }
  }
}

bool is_mount_point(const fs::path& directory) {
  struct stat inside {
  }, parent{};
  return ::stat(directory.c_str(), &inside) == 0 &&
         ::stat(directory.parent_path().c_str(), &parent) == 0 && inside.st_dev != parent.st_dev;
}

fs::path resolved(const fs::path& directory) {
  fs::path path = fs::absolute(directory).lexically_normal();
  if (!path.has_filename()) path = path.parent_path();
  std::error_code error;
  if (fs::is_symlink(fs::symlink_status(path, error))) path = fs::canonical(path, error);
  return path;
}

}  // namespace

OutputSet::OutputSet(const fs::path& directory)
    : directory_(directory), target_(resolved(directory)) {
  std::error_code error;
  const fs::file_status status = fs::status(target_, error);
  if (fs::exists(status) && !fs::is_directory(status))
    throw OutputError(directory_, "it exists and is not a directory");
  if (fs::exists(status) && is_mount_point(target_))
    throw OutputError(directory_,
                      "it is a mount point, and a set is swapped in beside it; write into a "
                      "directory inside it");
  create_parents();
  remove_leftovers(target_);
  staging_ = target_.parent_path() / sibling_name(target_, "partial", ::getpid());
  if (::mkdir(staging_.c_str(), 0777) != 0) {
    const int reason = errno;
    remove_created_parents();
    throw OutputError(directory_, system_reason(reason));
  }
}

OutputSet::~OutputSet() {
  abandon();
}

std::string OutputSet::unchanged() const {
  return "nothing written, " + directory_.string() + " is as it was";
}

void OutputSet::create_parents() {
  fs::path missing;
  for (fs::path parent = target_.parent_path(); !fs::exists(parent); parent = parent.parent_path())
    missing = parent;
  if (missing.empty()) return;
  std::error_code error;
  fs::create_directories(target_.parent_path(), error);
  if (error) {
    first_created_parent_ = missing;
    remove_created_parents();
    throw OutputError(directory_, error.message());
  }
  first_created_parent_ = missing;
}

void OutputSet::remove_created_parents() {
  if (first_created_parent_.empty()) return;
  std::error_code error;
  for (fs::path parent = target_.parent_path();; parent = parent.parent_path()) {
    if (!fs::remove(parent, error) || parent == first_created_parent_) break;
  }
}

void OutputSet::write(const std::string& name, const std::function<void(std::ostream&)>& write) {
  write_into([&](const fs::path& into) { write_file_atomically(into / name, write); });
}

void OutputSet::write_into(const std::function<void(const fs::path&)>& write) {
  try {
    write(staging_);
  } catch (const OutputError& error) {
    throw OutputError(directory_ / error.path().lexically_relative(staging_), error.reason(),
                      unchanged());
  }
}

void OutputSet::commit() {
  {
    const std::lock_guard lock(mutex_);
    if (state_ != State::open) throw OutputError(directory_, "the set was abandoned");
    try {
      swap_in();
    } catch (const OutputError& error) {
      throw OutputError(error.path(), error.reason(), unchanged());
    }
    state_ = State::committed;
  }
  // The new set is in place: a failed flush of PARENT only means the swap
  // may not survive a crash of the system, not that it did not happen.
  try {
    sync_directory(target_.parent_path());
  } catch (const OutputError&) {
  }
  std::error_code error;
  if (!retired_.empty()) fs::remove_all(retired_, error);  // else the next run removes it
}

void OutputSet::swap_in() {
  if (fs::exists(fs::symlink_status(target_))) {
    try {
      carry_over(target_, staging_);
    } catch (const fs::filesystem_error& error) {
      throw OutputError(directory_ / error.path1().lexically_relative(target_),
                        error.code().message());
    }
  }
  sync_directory(staging_);
  if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0) {
    retired_ = staging_;
  } else if (errno == ENOENT) {  // a first run: DIR does not exist
    if (::rename(staging_.c_str(), target_.c_str()) != 0)
      throw OutputError(directory_, system_reason(errno));
  } else if (errno == EINVAL || errno == ENOSYS || errno == ENOTSUP) {
    // No atomic exchange on this file system: two renames, and a leftover
    // .NAME.old-PID that the next run puts back if DIR is missing.
    retired_ = target_.parent_path() / sibling_name(target_, "old", ::getpid());
    if (::rename(target_.c_str(), retired_.c_str()) != 0)
      throw OutputError(directory_, system_reason(errno));
    if (::rename(staging_.c_str(), target_.c_str()) != 0) {
      const int reason = errno;
      ::rename(retired_.c_str(), target_.c_str());
      throw OutputError(directory_, system_reason(reason));
    }
  } else {
    throw OutputError(directory_, system_reason(errno));
  }
}

// The writers of other threads may still add files to the sibling while it
// is removed (an interrupt during the writing): removed again until it is
// gone; once it is, their files cannot be created.
void OutputSet::remove_staging() {
  constexpr int kAttempts = 1000;
  std::error_code error;
  for (int attempt = 0; attempt < kAttempts && fs::exists(fs::symlink_status(staging_, error));
       ++attempt)
    fs::remove_all(staging_, error);
}

bool OutputSet::abandon() {
  const std::lock_guard lock(mutex_);
  if (state_ != State::open) return false;
  state_ = State::abandoned;
  remove_staging();
  remove_created_parents();
  return true;
}

}  // namespace alidade::io
