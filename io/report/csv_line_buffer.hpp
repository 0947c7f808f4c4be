// The line buffer of the CSV outputs (residuals.csv, eo.csv, points.csv):
// text, fields and numbers appended to one buffer, written to the stream
// when it is full and at the end. Numbers by std::to_chars in the general
// form with a given number of significant digits: the text of printf's
// %.Ng (rounded correctly to nearest), without a format string parsed or a
// string built per number.
#pragma once

#include <charconv>
#include <ostream>
#include <string>
#include <string_view>

namespace alidade::io {

class CsvLineBuffer {
 public:
  explicit CsvLineBuffer(std::ostream& out) : out_(out) { text_.reserve(kFlushBytes + 256); }
  ~CsvLineBuffer() { flush(); }
  CsvLineBuffer(const CsvLineBuffer&) = delete;
  CsvLineBuffer& operator=(const CsvLineBuffer&) = delete;

  void text(std::string_view part) { text_.append(part); }
  void character(char c) { text_.push_back(c); }
  // `significant` digits, %g's choice between fixed and exponent form.
  void number(double value, int significant) {
    char digits[32];
    const auto end = std::to_chars(digits, digits + sizeof digits, value,
                                   std::chars_format::general, significant);
    text_.append(digits, end.ptr);
  }
  // A CSV field: quoted (quotes doubled) when it holds a comma, quote or line break.
  void field(std::string_view part) {
    if (part.find_first_of(",\"\n") == std::string_view::npos) return text(part);
    character('"');
    for (const char c : part) c == '"' ? text("\"\"") : character(c);
    character('"');
  }
  void end_line() {
    character('\n');
    if (text_.size() >= kFlushBytes) flush();
  }

 private:
  static constexpr std::size_t kFlushBytes = 1 << 16;
  void flush() {
    out_.write(text_.data(), static_cast<std::streamsize>(text_.size()));
    text_.clear();
  }
  std::ostream& out_;
  std::string text_;
};

}  // namespace alidade::io
