#include "alidade/io/project/tokenizer.hpp"

#include "alidade/io/files/utf8.hpp"

#include <array>

namespace alidade::io {

namespace {

bool is_blank(char ch) {
  return ch == ' ' || ch == '\t' || ch == '\r';
}

// Printable ASCII that neither separates, quotes, comments nor splits a
// key: the bytes of nearly every token, taken without further checks.
constexpr std::array<bool, 256> kPlain = [] {
  std::array<bool, 256> plain{};
  for (int byte = 0x21; byte < 0x7f; ++byte) plain[byte] = true;
  plain['"'] = plain['#'] = plain['='] = false;
  return plain;
}();

bool is_plain(char ch) {
  return kPlain[static_cast<unsigned char>(ch)];
}

// Checks the byte at `at` and returns the length of the character there.
std::size_t checked_character(std::string_view line, std::size_t at,
                              const SourcePosition& position) {
  const auto byte = static_cast<unsigned char>(line[at]);
  if (byte >= 0x20 && byte < 0x7f) return 1;
  if (byte == '\t' || byte == '\r') return 1;
  if (byte < 0x80) fail(position, "control character in project file", line.substr(at, 1));
  const std::size_t length = utf8_sequence_length(line, at);
  if (length == 0) fail(position, "malformed UTF-8 in project file", line.substr(at, 1));
  return length;
}

// Scans a quoted value starting at the opening quote `open`; returns the
// index one past the closing quote.
std::size_t closing_quote(std::string_view line, std::size_t open, const SourcePosition& position) {
  std::size_t at = open + 1;
  while (at < line.size() && line[at] != '"') at += checked_character(line, at, position);
  if (at >= line.size()) fail(position, "unterminated quoted string", line.substr(open));
  return at + 1;
}

}  // namespace

void tokenize_line(std::string_view line, const SourcePosition& position,
                   std::vector<Token>& tokens) {
  tokens.clear();
  std::size_t at = 0;
  while (at < line.size()) {
    if (is_blank(line[at])) {
      ++at;
      continue;
    }
    if (line[at] == '#') return;
    const std::size_t start = at;
    Token token;
    std::size_t value_start = start;
    while (at < line.size()) {
      while (at < line.size() && is_plain(line[at])) ++at;
      if (at == line.size()) break;
      const char ch = line[at];
      if (is_blank(ch) || ch == '#') break;
      if (ch == '"') {
        if (at != value_start) {
          fail(position, "a quote may only open a token or a value", line.substr(start));
        }
        const std::size_t end = closing_quote(line, at, position);
        token.value = line.substr(at + 1, end - at - 2);
        token.quoted = true;
        if (end < line.size() && !is_blank(line[end]) && line[end] != '#') {
          fail(position, "text after a closing quote", line.substr(start));
        }
        at = end;
        break;
      }
      if (ch == '=' && token.key.empty()) {
        if (at == start) fail(position, "empty key before '='", line.substr(start));
        token.key = line.substr(start, at - start);
        value_start = at + 1;
      }
      at += checked_character(line, at, position);
    }
    if (!token.quoted) token.value = line.substr(value_start, at - value_start);
    token.text = line.substr(start, at - start);
    tokens.push_back(token);
  }
}

}  // namespace alidade::io
