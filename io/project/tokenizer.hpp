// Splits one line of a project file into tokens (docs/project-format.md).
//
//  - Blanks (space, tab, and CR, so that CRLF files read as LF files)
//    separate tokens.
//  - `#` outside quotes starts a comment that runs to the end of the line,
//    also in the middle of a token (`12.5#note` is the token `12.5`).
//  - `"double quoted"` text may hold blanks and `#`; there are no escapes.
//    A quote may open a token or a value (`title="a b"`), and the closing
//    quote must end the token. An unterminated quote is an error.
//  - An unquoted token holding `=` is a key=value field, split at its first
//    `=`; a key must not be empty. Every other token is a positional field.
//  - Bytes below 0x20 (except tab and CR), DEL, and malformed UTF-8 are
//    errors naming the byte.
#pragma once

#include "alidade/io/project/source_position.hpp"

#include <string_view>
#include <vector>

namespace alidade::io {

struct Token {
  std::string_view key;    // empty for a positional field
  std::string_view value;  // without its quotes
  std::string_view text;   // the token as written, for messages
  bool quoted = false;     // the value was written in quotes
};

// Replaces `tokens` with the tokens of `line` (which holds no '\n'), in order.
void tokenize_line(std::string_view line, const SourcePosition& position,
                   std::vector<Token>& tokens);

}  // namespace alidade::io
