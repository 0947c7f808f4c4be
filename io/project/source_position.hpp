// Where the parser stands (file as displayed, 1-based line) and the one way it
// reports bad input: models::InputError naming that place and the offending
// token. A position is two words so that building one per record costs
// nothing; the SourceLocation (with its string copy) is made on demand.
#pragma once

#include "alidade/models/input_error.hpp"

#include <string>
#include <string_view>

namespace alidade::io {

struct SourcePosition {
  const std::string* file = nullptr;  // display name; outlives the position
  int line = 0;

  models::SourceLocation location() const { return {file ? *file : std::string(), line}; }
};

// Throws InputError(position, message, token). Bytes of the token that are
// not printable ASCII or UTF-8 are shown as \xNN so that messages stay text.
[[noreturn]] void fail(const SourcePosition& position, const std::string& message,
                       std::string_view token = {});

}  // namespace alidade::io
