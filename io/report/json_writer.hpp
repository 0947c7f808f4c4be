// A streaming JSON writer: values go to the stream as they are given, no
// document tree is held. The layout is nlohmann::json's dump(2) (two spaces
// per level, one member or element per line, `[]` and `{}` for empty
// containers) except inside a container opened with Layout::one_line,
// which is written on one line without spaces, as dump() writes it, and
// arrays of numbers, always on one line.
// Numbers: integers as integers; doubles in the shortest form that reads
// back to the same double, with ".0" on integral values (as nlohmann writes
// them), non-finite ones as null. Strings are escaped as JSON requires
// (quote, backslash, control characters); other bytes pass through as UTF-8.
// Misuse (a value where a key is due, unbalanced ends) throws std::logic_error.
#pragma once

#include "alidade/models/pipeline/observation_rows.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace alidade::io {

class JsonWriter {
 public:
  enum class Layout { indented, one_line };

  explicit JsonWriter(std::ostream& out) : out_(out) {}
  // Writes what is still buffered.
  ~JsonWriter();
  JsonWriter(const JsonWriter&) = delete;
  JsonWriter& operator=(const JsonWriter&) = delete;

  void begin_object(Layout layout = Layout::indented);
  void end_object();
  void begin_array(Layout layout = Layout::indented);
  void end_array();
  // The member name of the next value; only inside an object.
  void key(std::string_view name);

  void value(std::string_view text);
  void value(const char* text) { value(std::string_view(text)); }
  void value(const std::string& text) { value(std::string_view(text)); }
  void value(double number);
  void value(bool flag);
  void value(int number) { integer(number); }
  void value(std::int64_t number) { integer(number); }
  // Arrays of numbers, on one line.
  void value(const std::vector<double>& numbers);
  void value(const models::ObservationRows<double>& numbers);
  void value(const std::vector<std::string>& texts);
  // A whole subtree, laid out as the writer lays out its own values.
  void value(const nlohmann::ordered_json& tree);
  void null();

  // key(name) then value(v).
  template <class Value>
  void member(std::string_view name, const Value& v) {
    key(name);
    value(v);
  }

 private:
  struct Level {
    bool object = false;
    bool one_line = false;
    bool empty = true;
  };
  // The text goes through a buffer of about kFlushBytes, written to the
  // stream when full and when the document is complete.
  static constexpr size_t kFlushBytes = 1 << 16;
  void emit(std::string_view text);
  void emit(char c) {
    buffer_.push_back(c);
    if (buffer_.size() >= kFlushBytes) flush();
  }
  void flush();
  void integer(std::int64_t number);
  void numbers_on_one_line(const double* numbers, size_t count);
  void write_string(std::string_view text);
  void before_value();
  void open(bool object, Layout layout);
  void close(bool object);
  void new_line(size_t depth);
  bool one_line() const { return !levels_.empty() && levels_.back().one_line; }

  std::ostream& out_;
  std::string buffer_;
  std::vector<Level> levels_;
  bool key_written_ = false;  // a key waits for its value
};

}  // namespace alidade::io
