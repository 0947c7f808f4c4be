#include "alidade/io/files/text_file.hpp"

#include "alidade/base/huge_pages.hpp"

#include <cstdio>
#include <memory>

namespace alidade::io {

std::optional<std::string> read_text_file(const std::filesystem::path& path) {
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"),
                                                             &std::fclose);
  if (!file) return std::nullopt;
  std::string text;
  std::error_code error;
  const auto size = std::filesystem::file_size(path, error);
  // Read into place; a file that is not regular or grows is read in chunks.
  std::size_t capacity = error ? std::size_t{1} << 16 : static_cast<std::size_t>(size) + 1;
  std::size_t length = 0;
  while (true) {
    text.reserve(capacity);
    base::advise_huge_pages(text.data(), text.capacity());
    text.resize(capacity);
    length += std::fread(text.data() + length, 1, capacity - length, file.get());
    if (length < capacity) break;
    capacity *= 2;
  }
  if (std::ferror(file.get())) return std::nullopt;
  text.resize(length);
  return text;
}

}  // namespace alidade::io
