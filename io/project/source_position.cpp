#include "alidade/io/project/source_position.hpp"

#include "alidade/io/files/utf8.hpp"

#include <cstdio>

namespace alidade::io {

namespace {

constexpr std::size_t kShownTokenBytes = 57;  // InputError shows up to 60 characters

// Keeps printable ASCII and well-formed UTF-8, escapes every other byte as
// \xNN, and shortens long tokens at a character boundary.
std::string printable(std::string_view token) {
  std::string text;
  std::size_t at = 0;
  while (at < token.size()) {
    if (text.size() >= kShownTokenBytes) {
      text += "...";
      break;
    }
    const auto byte = static_cast<unsigned char>(token[at]);
    const std::size_t length = utf8_sequence_length(token, at);
    if (length == 0 || byte < 0x20 || byte == 0x7f) {
      char escaped[5];
      std::snprintf(escaped, sizeof escaped, "\\x%02X", byte);
      text += escaped;
      ++at;
    } else {
      text.append(token, at, length);
      at += length;
    }
  }
  return text;
}

}  // namespace

void fail(const SourcePosition& position, const std::string& message, std::string_view token) {
  throw models::InputError(position.location(), message, printable(token));
}

}  // namespace alidade::io
