// Atomic output files (docs/command-line.md): the content is written to
// DIR/.NAME.tmp, flushed to the disk (fsync) and renamed to DIR/NAME, so a
// partial file never stands under its final name. DIR must exist. Throws
// io::OutputError naming the file and the system's reason (no space left on
// the device, permission denied) when it cannot be written or renamed; the
// temporary is then removed and a previous DIR/NAME is left as it was.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>

namespace alidade::io {

void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write);

// Flushes the directory entry list of `directory` to the disk (fsync of the
// directory), so that files created or renamed in it survive a crash.
// Throws io::OutputError naming the directory.
void sync_directory(const std::filesystem::path& directory);

}  // namespace alidade::io
