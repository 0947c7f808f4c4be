#include "alidade/io/project/record.hpp"

#include <algorithm>
#include <string>

namespace alidade::io {

Record::Record(std::string_view line, std::span<const Token> tokens, const SourcePosition& position,
               RecordScratch& scratch)
    : line_(line), position_(position), scratch_(scratch) {
  scratch_.positional.clear();
  scratch_.keyed.clear();
  const Token& first = tokens.front();
  if (!first.key.empty() || first.quoted) io::fail(position_, "expected a record name", first.text);
  for (const Token& token : tokens) {
    (token.key.empty() ? scratch_.positional : scratch_.keyed).push_back(&token);
  }
  scratch_.used.assign(scratch_.keyed.size(), 0);
}

void Record::expect_fields(std::size_t min, std::size_t max, std::string_view usage) const {
  const std::size_t count = field_count();
  if (count >= min && count <= max) return;
  std::string message = std::string(name()) + ": expected " + std::string(usage) + ", got " +
                        std::to_string(count) + (count == 1 ? " field" : " fields");
  // Too many fields: show the first extra one; too few: show the line.
  if (count > max) fail(message, scratch_.positional[max + 1]->text);
  fail(message, line_);
}

std::string_view Record::id(std::size_t i) const {
  const std::string_view text = field(i);
  // An unquoted token is never empty and holds no blanks: only a quoted one needs the check.
  if (scratch_.positional[i + 1]->quoted) check_id(text, position_);
  return text;
}

const Token* Record::key(std::string_view key) {
  const Token* found = nullptr;
  for (std::size_t i = 0; i < scratch_.keyed.size(); ++i) {
    const Token* token = scratch_.keyed[i];
    if (token->key != key) continue;
    if (found) fail("key '" + std::string(key) + "' given twice", token->text);
    found = token;
    scratch_.used[i] = 1;
  }
  if (found && found->value.empty())
    fail("key '" + std::string(key) + "' needs a value", found->text);
  return found;
}

void Record::accept_all_keys() {
  scratch_.used.assign(scratch_.keyed.size(), 1);
}

void Record::finish() const {
  for (std::size_t i = 0; i < scratch_.keyed.size(); ++i) {
    if (!scratch_.used[i]) {
      const Token* token = scratch_.keyed[i];
      fail("unknown key '" + std::string(token->key) + "' for record " + std::string(name()),
           token->text);
    }
  }
}

void check_id(std::string_view text, const SourcePosition& position) {
  if (text.empty()) fail(position, "expected an identifier, got an empty one", text);
  if (std::any_of(text.begin(), text.end(), [](char ch) { return ch == ' ' || ch == '\t'; })) {
    fail(position, "an identifier may not hold blanks", text);
  }
}

}  // namespace alidade::io
