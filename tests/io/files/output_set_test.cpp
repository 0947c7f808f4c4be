// io::OutputSet and io::write_file_atomically (io/files/output_set.hpp,
// io/files/atomic_file.hpp): a first run, a replacement that keeps the
// user's files, abandoning, leftovers of dead processes removed and nothing
// else, errors naming the file under DIR with the system's reason. What a
// reader sees while a real run is killed is tested from outside the program
// (tests/cli/output_set_test.py).
#include "alidade/io/files/output_set.hpp"
#include "alidade/io/files/atomic_file.hpp"
#include "alidade/io/files/output_error.hpp"

#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <thread>

namespace fs = std::filesystem;
using alidade::io::OutputError;
using alidade::io::OutputSet;

namespace {

fs::path fresh_directory(const std::string& name) {
  const fs::path directory = fs::temp_directory_path() / ("alidade_output_set_test_" + name);
  fs::remove_all(directory);
  fs::create_directories(directory);
  return directory;
}

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void write(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

std::set<std::string> entries(const fs::path& directory) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(directory))
    names.insert(entry.path().filename().string());
  return names;
}

void write_set(const fs::path& directory, const std::string& content) {
  OutputSet set(directory);
  set.write("a.txt", [&](std::ostream& out) { out << content; });
  set.write("b.txt", [&](std::ostream& out) { out << content << content; });
  set.commit();
}

// The process id of a child that has exited (a process that is not running).
pid_t dead_pid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);
  return child;
}

}  // namespace

TEST_CASE("output set: a first run creates DIR and its parents with the whole set") {
  const fs::path parent = fresh_directory("first");
  const fs::path out = parent / "deeper" / "block.out";
  write_set(out, "one");
  CHECK(read(out / "a.txt") == "one");
  CHECK(read(out / "b.txt") == "oneone");
  CHECK(entries(out) == std::set<std::string>{"a.txt", "b.txt"});
  CHECK(entries(parent / "deeper") == std::set<std::string>{"block.out"});  // no sibling left
}

TEST_CASE("output set: a second run replaces the set and keeps the user's files") {
  const fs::path parent = fresh_directory("replace");
  const fs::path out = parent / "block.out";
  write_set(out, "old");
  write(out / "notes.txt", "mine");
  fs::create_directories(out / "sub");
  write(out / "sub" / "more.txt", "mine too");
  write(out / ".a.txt.tmp", "a leftover of an older writer");
  write_set(out, "new");
  CHECK(read(out / "a.txt") == "new");
  CHECK(read(out / "b.txt") == "newnew");
  CHECK(read(out / "notes.txt") == "mine");
  CHECK(read(out / "sub" / "more.txt") == "mine too");
  CHECK(entries(out) == std::set<std::string>{"a.txt", "b.txt", "notes.txt", "sub"});
  CHECK(entries(parent) == std::set<std::string>{"block.out"});
}

TEST_CASE("output set: a set destroyed without commit leaves DIR as it was") {
  const fs::path parent = fresh_directory("abandon");
  const fs::path out = parent / "block.out";
  write_set(out, "old");
  {
    OutputSet set(out);
    set.write("a.txt", [](std::ostream& out) { out << "new"; });
  }
  CHECK(read(out / "a.txt") == "old");
  CHECK(entries(parent) == std::set<std::string>{"block.out"});
  {
    OutputSet set(parent / "new" / "parents" / "x.out");
    CHECK(set.abandon());
    CHECK_FALSE(set.abandon());
  }
  CHECK_FALSE(fs::exists(parent / "new"));  // the parents it created are removed too
}

TEST_CASE("output set: abandoned while another thread still writes into it, nothing is left") {
  // An interrupt abandons the set from its own thread while the command's
  // threads keep writing files into the sibling: each abandon falls in a
  // stream of files being created, which a single removal of the sibling
  // (its entries listed, then removed, then the directory) can miss.
  const fs::path parent = fresh_directory("abandon_while_writing");
  const fs::path out = parent / "block.out";
  write_set(out, "old");
  for (int round = 0; round < 50; ++round) {
    OutputSet set(out);
    std::atomic<int> written{0};
    std::thread writer([&] {
      // Bounded, so that a sibling that is never removed ends the test as a failure.
      for (int k = 0; k < 2000; ++k) {
        try {
          set.write(std::string("f").append(std::to_string(k)),
                    [](std::ostream& file) { file << "new"; });
          ++written;
        } catch (const OutputError&) {
          return;  // the sibling is gone
        }
      }
    });
    while (written < 5 + round % 7) std::this_thread::yield();
    CHECK(set.abandon());
    writer.join();
    INFO("round " << round);
    CHECK(entries(parent) == std::set<std::string>{"block.out"});
  }
  CHECK(read(out / "a.txt") == "old");
}

TEST_CASE("output set: leftovers of dead processes are removed, nothing else") {
  const fs::path parent = fresh_directory("leftovers");
  const fs::path out = parent / "block.out";
  write_set(out, "old");
  const std::string dead = std::to_string(dead_pid());
  const std::string alive = std::to_string(::getppid());
  for (const std::string& name :
       {".block.out.partial-" + dead, ".block.out.old-" + dead, ".block.out.partial-" + alive,
        std::string(".block.out.partial-x1"), ".other.out.partial-" + dead,
        "block.out.partial-" + dead})
    fs::create_directories(parent / name);
  write_set(out, "new");
  CHECK(entries(parent) ==
        std::set<std::string>{"block.out", ".block.out.partial-" + alive, ".block.out.partial-x1",
                              ".other.out.partial-" + dead, "block.out.partial-" + dead});
}

TEST_CASE("output set: an old set left by a swap killed between two renames is put back") {
  const fs::path parent = fresh_directory("put_back");
  const fs::path old_set = parent / (".block.out.old-" + std::to_string(dead_pid()));
  fs::create_directories(old_set);
  write(old_set / "a.txt", "old");
  OutputSet set(parent / "block.out");  // DIR is missing: the old set comes back first
  CHECK(read(parent / "block.out" / "a.txt") == "old");
}

TEST_CASE("output set: a write error names the file under DIR, the reason, and DIR unchanged") {
  const fs::path parent = fresh_directory("error");
  const fs::path out = parent / "block.out";
  write_set(out, "old");
  OutputSet set(out);
  try {
    set.write_into([&](const fs::path& into) {
      alidade::io::write_file_atomically(into / "missing-folder" / "c.txt",
                                         [](std::ostream& out) { out << "new"; });
    });
    FAIL("no error");
  } catch (const OutputError& error) {
    // The folder does not exist: the reason is the system's (ENOENT).
    CHECK(error.path() == out / "missing-folder" / "c.txt");
    CHECK(std::string(error.what()) ==
          (out / "missing-folder" / "c.txt").string() +
              ": cannot be written: No such file or directory (nothing written, " + out.string() +
              " is as it was)");
  }
  CHECK(read(out / "a.txt") == "old");
}

TEST_CASE("output set: DIR that is a file cannot be written, and nothing is created") {
  const fs::path parent = fresh_directory("file");
  write(parent / "block.out", "a file");
  CHECK_THROWS_WITH(
      OutputSet(parent / "block.out"),
      (parent / "block.out").string() + ": cannot be written: it exists and is not a directory");
  CHECK(entries(parent) == std::set<std::string>{"block.out"});
}

TEST_CASE("atomic file: /dev/full gives 'No space left on device' naming the file") {
  // /dev/full accepts open(2) and fails every write(2) with ENOSPC, as a full disk does;
  // the rename of the temporary onto it is never reached.
  if (!fs::exists("/dev/full")) {
    WARN("skipped: no /dev/full on this system");
    return;
  }
  const fs::path parent = fresh_directory("full");
  fs::create_symlink("/dev/full", parent / ".x.txt.tmp");
  CHECK_THROWS_WITH(
      alidade::io::write_file_atomically(
          parent / "x.txt", [](std::ostream& out) { out << std::string(1 << 17, 'x'); }),
      (parent / "x.txt").string() + ": cannot be written: No space left on device");
  CHECK_FALSE(fs::exists(parent / "x.txt"));
}
