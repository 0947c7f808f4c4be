// The one exception type for bad user input: it carries where (file and
// line, when known) and the offending token, and formats as
//     FILE:LINE: MESSAGE (got 'TOKEN')
// or FILE: MESSAGE when there is no line (a file read whole, a JSON file).
// Programming errors are assertions, never InputError.
#pragma once

#include <stdexcept>
#include <string>

namespace alidade::models {

struct SourceLocation {
  std::string file;  // as given on the command line or in `include`
  int line = 0;      // 1-based; 0 when there is no line
};

class InputError : public std::runtime_error {
 public:
  InputError(SourceLocation where, std::string message, std::string token = {})
      : std::runtime_error(format(where, message, token)),
        where_(std::move(where)),
        token_(std::move(token)) {}

  const SourceLocation& where() const { return where_; }
  const std::string& token() const { return token_; }

 private:
  static std::string format(const SourceLocation& where, const std::string& message,
                            const std::string& token) {
    std::string text;
    if (!where.file.empty()) {
      text += where.file;
      if (where.line > 0) text.append(":").append(std::to_string(where.line));
      text += ": ";
    }
    text += message;
    if (!token.empty())
      text += " (got '" + (token.size() > 60 ? token.substr(0, 60) + "..." : token) + "')";
    return text;
  }
  SourceLocation where_;
  std::string token_;
};

}  // namespace alidade::models
