// A command's output directory DIR, replaced as one set of files
// (docs/command-line.md, "Output directory").
//
// The new set is written into a fresh sibling directory PARENT/.NAME.partial-PID
// (NAME the last component of DIR, PID this process) and swapped in by
// commit(): with renameat2(RENAME_EXCHANGE) when DIR exists, one atomic
// exchange of the two directory entries (the old set, now under the sibling
// name, is then removed), with rename(2) when it does not. A reader of DIR
// sees the complete old set or the complete new one, never a mix. Files of
// DIR that the new set does not contain (the user's own) are carried into
// the new set as hard links before the swap; `.FILE.tmp` leftovers of the
// set's own files are not. Files, the sibling directory and PARENT are
// flushed to the disk (fsync) before and after the swap.
//
// Preparing a set (the constructor) checks that DIR can be written before
// any work is done: it creates the missing parent directories and the
// sibling, and removes the leftovers of interrupted runs for DIR
// (`.NAME.partial-PID` and `.NAME.old-PID` of processes no longer running;
// nothing else). Failures throw io::OutputError naming DIR or its file and
// the system's reason; DIR is then as it was. DIR may not be a mount point
// (its sibling could not be renamed onto it). A set that is destroyed
// without commit() removes its sibling and the parents it created;
// abandon() does so from another thread (an interrupt), also while threads
// of the set's own are still writing into it, and is a no-op once the set
// is committed.
#pragma once

#include <filesystem>
#include <functional>
#include <mutex>
#include <ostream>
#include <string>

namespace alidade::io {

class OutputSet {
 public:
  explicit OutputSet(const std::filesystem::path& directory);
  ~OutputSet();
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  // DIR as given.
  const std::filesystem::path& directory() const { return directory_; }

  // Writes the file NAME of the set (atomic_file.hpp).
  void write(const std::string& name, const std::function<void(std::ostream&)>& write);
  // Runs a writer that takes the directory to write into (the sibling); its
  // io::OutputError is reported with the file's path under DIR.
  void write_into(const std::function<void(const std::filesystem::path&)>& write);

  void commit();
  // Whether it removed the sibling (false once committed or abandoned).
  bool abandon();

 private:
  void create_parents();
  void swap_in();
  void remove_created_parents();
  void remove_staging();
  std::string unchanged() const;  // the note of a failure after preparing

  std::filesystem::path directory_;  // as given, for messages
  std::filesystem::path target_;     // DIR resolved (absolute, symbolic links followed)
  std::filesystem::path staging_;    // PARENT/.NAME.partial-PID
  std::filesystem::path retired_;    // where the old set is after the swap
  std::filesystem::path first_created_parent_;
  std::mutex mutex_;
  enum class State { open, committed, abandoned } state_ = State::open;
};

}  // namespace alidade::io
