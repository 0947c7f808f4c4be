// Atomic output files (see atomic_file.hpp). The content goes through a
// stream buffer over the POSIX descriptor, which keeps the errno of the
// first failed write(2), so the error names the reason (ENOSPC, EDQUOT,
// EIO) instead of a bare stream failure. On Linux the buffer starts the
// write-back of every kWriteBackBytes written (sync_file_range, which does
// not wait for it), so that the disk writes a large file while the rest is
// formatted and the closing fsync waits only for the tail: the flush of a
// 470 MB result.json is then mostly hidden behind its formatting.
#include "alidade/io/files/atomic_file.hpp"
#include "alidade/io/files/output_error.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <streambuf>

namespace alidade::io {
namespace {

class DescriptorBuffer final : public std::streambuf {
 public:
  explicit DescriptorBuffer(int descriptor) : descriptor_(descriptor) { reset(); }
  int error() const { return error_; }

 protected:
  int_type overflow(int_type c) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return drain() ? 0 : -1; }

 private:
  void reset() { setp(buffer_.data(), buffer_.data() + buffer_.size()); }
  bool drain() {
    const char* next = pbase();
    while (error_ == 0 && next < pptr()) {
      const ssize_t written = ::write(descriptor_, next, static_cast<size_t>(pptr() - next));
      if (written >= 0) {
        next += written;
        written_ += written;
      } else if (errno != EINTR) {
        error_ = errno;
      }
    }
    reset();
    start_write_back();
    return error_ == 0;
  }

  // The write-back of what was written since the last start, once it is kWriteBackBytes.
  void start_write_back() {
#if defined(__linux__) && defined(SYNC_FILE_RANGE_WRITE)
    if (written_ - written_back_ < kWriteBackBytes) return;
    ::sync_file_range(descriptor_, written_back_, written_ - written_back_, SYNC_FILE_RANGE_WRITE);
    written_back_ = written_;
#endif
  }

  static constexpr off_t kWriteBackBytes = off_t{1} << 24;
  int descriptor_;
  int error_ = 0;
  off_t written_ = 0, written_back_ = 0;
  std::array<char, 1 << 16> buffer_;
};

// Writes the content to the open descriptor and flushes it to the disk;
// the errno of the first failure, 0 on success.
int write_and_sync(int descriptor, const std::function<void(std::ostream&)>& write) {
  DescriptorBuffer buffer(descriptor);
  std::ostream out(&buffer);
  write(out);
  out.flush();
  if (buffer.error() != 0) return buffer.error();
  if (!out) return EIO;
  return ::fsync(descriptor) == 0 ? 0 : errno;
}

}  // namespace

void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write) {
  // Appended, not `"." + name`: GCC 12 misreads that concatenation (-Wrestrict).
  std::string temporary_name = ".";
  temporary_name += path.filename().string();
  temporary_name += ".tmp";
  const std::filesystem::path temporary = path.parent_path() / temporary_name;
  const int descriptor = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (descriptor < 0) throw OutputError(path, system_reason(errno));
  int error = 0;
  try {
    error = write_and_sync(descriptor, write);
  } catch (...) {
    ::close(descriptor);
    ::unlink(temporary.c_str());
    throw;
  }
  if (::close(descriptor) != 0 && error == 0) error = errno;
  if (error == 0 && ::rename(temporary.c_str(), path.c_str()) != 0) error = errno;
  if (error != 0) {
    ::unlink(temporary.c_str());
    throw OutputError(path, system_reason(error));
  }
}

void sync_directory(const std::filesystem::path& directory) {
  const int descriptor = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (descriptor < 0) throw OutputError(directory, system_reason(errno));
  // Some file systems cannot sync a directory (EINVAL): their entries are
  // then as durable as the system makes them.
  const int error = ::fsync(descriptor) == 0 || errno == EINVAL ? 0 : errno;
  ::close(descriptor);
  if (error != 0) throw OutputError(directory, system_reason(error));
}

}  // namespace alidade::io
