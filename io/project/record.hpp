// One record of a project file: its name, positional fields and key=value
// fields, with the checks every record shares: positional field counts, a
// key given at most once, no key the record does not know, identifiers
// without blanks.
//
// A Record views the tokens of one line; it is built once per line and
// checks keys as the record's parser asks for them, so `finish()` must be
// called after the last `key()` to reject the keys nobody asked for.
#pragma once

#include "alidade/io/project/source_position.hpp"
#include "alidade/io/project/tokenizer.hpp"

#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

namespace alidade::io {

// Storage a Record reuses from line to line, so that records allocate nothing.
struct RecordScratch {
  std::vector<const Token*> positional;
  std::vector<const Token*> keyed;
  std::vector<char> used;
};

class Record {
 public:
  // `tokens` is the tokenized line, not empty. Positional and key=value fields
  // may be mixed; the first token is the record name and must be positional.
  Record(std::string_view line, std::span<const Token> tokens, const SourcePosition& position,
         RecordScratch& scratch);

  std::string_view name() const { return scratch_.positional.front()->value; }
  const SourcePosition& position() const { return position_; }

  // Positional fields after the record name.
  std::size_t field_count() const { return scratch_.positional.size() - 1; }
  std::string_view field(std::size_t i) const { return scratch_.positional[i + 1]->value; }
  // Fails unless min <= field_count() <= max; `usage` shows the fields.
  void expect_fields(std::size_t min, std::size_t max, std::string_view usage) const;
  // Positional field i as an identifier: not empty, no blanks.
  std::string_view id(std::size_t i) const;

  // The value of `key`, or nullptr when the record does not give it.
  const Token* key(std::string_view key);
  // Fails on the first key=value field that no key() call asked for.
  void finish() const;

  std::span<const Token* const> keyed() const { return scratch_.keyed; }
  // Marks every key=value field as known (for records that read keyed()).
  void accept_all_keys();

  [[noreturn]] void fail(const std::string& message, std::string_view token) const {
    io::fail(position_, message, token);
  }

 private:
  std::string_view line_;
  SourcePosition position_;
  RecordScratch& scratch_;
};

// Fails unless `text` is a usable identifier: not empty, no blanks.
void check_id(std::string_view text, const SourcePosition& position);

}  // namespace alidade::io
