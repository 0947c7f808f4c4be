// The streaming JSON writer (see json_writer.hpp).
#include "alidade/io/report/json_writer.hpp"

#include <fmt/compile.h>
#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace alidade::io {

JsonWriter::~JsonWriter() {
  flush();
}

void JsonWriter::flush() {
  out_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
  buffer_.clear();
}

void JsonWriter::emit(std::string_view text) {
  buffer_.append(text);
  if (buffer_.size() >= kFlushBytes) flush();
}

void JsonWriter::new_line(size_t depth) {
  emit('\n');
  for (size_t i = 0; i < depth; ++i) emit("  ");
}

// The separator and line break before a value or key at the current level.
void JsonWriter::before_value() {
  if (key_written_) {
    key_written_ = false;
    return;
  }
  if (levels_.empty()) return;
  Level& level = levels_.back();
  if (level.object) throw std::logic_error("JSON writer: a value inside an object needs a key");
  if (!level.empty) emit(',');
  level.empty = false;
  if (!level.one_line) new_line(levels_.size());
}

void JsonWriter::key(std::string_view name) {
  if (levels_.empty() || !levels_.back().object || key_written_)
    throw std::logic_error("JSON writer: key \"" + std::string(name) + "\" outside an object");
  Level& level = levels_.back();
  if (!level.empty) emit(',');
  level.empty = false;
  if (!level.one_line) new_line(levels_.size());
  write_string(name);
  emit(level.one_line ? ":" : ": ");
  key_written_ = true;
}

void JsonWriter::open(bool object, Layout layout) {
  before_value();
  emit(object ? '{' : '[');
  levels_.push_back({object, one_line() || layout == Layout::one_line, true});
}

void JsonWriter::close(bool object) {
  if (levels_.empty() || levels_.back().object != object || key_written_)
    throw std::logic_error("JSON writer: unbalanced end of an object or array");
  const Level level = levels_.back();
  levels_.pop_back();
  if (!level.empty && !level.one_line) new_line(levels_.size());
  emit(object ? '}' : ']');
  if (levels_.empty()) {
    emit('\n');
    flush();
  }
}

void JsonWriter::begin_object(Layout layout) {
  open(true, layout);
}
void JsonWriter::end_object() {
  close(true);
}
void JsonWriter::begin_array(Layout layout) {
  open(false, layout);
}
void JsonWriter::end_array() {
  close(false);
}

void JsonWriter::value(std::string_view text) {
  before_value();
  write_string(text);
}

void JsonWriter::write_string(std::string_view text) {
  emit('"');
  size_t plain = 0;  // start of the run of characters that need no escape
  for (size_t k = 0; k < text.size(); ++k) {
    const char c = text[k];
    const auto u = static_cast<unsigned char>(c);
    if (c != '"' && c != '\\' && u >= 0x20) continue;
    emit(text.substr(plain, k - plain));
    plain = k + 1;
    if (u < 0x20)
      emit(fmt::format("\\u{:04x}", u));
    else
      emit('\\'), emit(c);
  }
  emit(text.substr(plain));
  emit('"');
}

void JsonWriter::value(double number) {
  before_value();
  if (!std::isfinite(number)) {
    emit("null");
    return;
  }
  // The format compiled in (FMT_COMPILE): the same text as the run-time "{}",
  // without parsing the format string for every number.
  char text[40];
  char* end = fmt::format_to(text, FMT_COMPILE("{}"), number);
  emit(std::string_view(text, end - text));
  // An integral double keeps a decimal point, so that it reads back as a double.
  if (std::string_view(text, end - text).find_first_of(".e") == std::string_view::npos) emit(".0");
}

void JsonWriter::integer(std::int64_t number) {
  before_value();
  char text[24];
  char* end = fmt::format_to(text, FMT_COMPILE("{}"), number);
  emit(std::string_view(text, end - text));
}

void JsonWriter::value(bool flag) {
  before_value();
  emit(flag ? "true" : "false");
}

void JsonWriter::null() {
  before_value();
  emit("null");
}

void JsonWriter::value(const std::vector<double>& numbers) {
  numbers_on_one_line(numbers.data(), numbers.size());
}

void JsonWriter::value(const models::ObservationRows<double>& numbers) {
  numbers_on_one_line(numbers.data(), numbers.size());
}

void JsonWriter::numbers_on_one_line(const double* numbers, size_t count) {
  begin_array(Layout::one_line);
  for (size_t k = 0; k < count; ++k) value(numbers[k]);
  end_array();
}

void JsonWriter::value(const std::vector<std::string>& texts) {
  begin_array();
  for (const auto& text : texts) value(text);
  end_array();
}

void JsonWriter::value(const nlohmann::ordered_json& tree) {
  if (tree.is_object()) {
    begin_object();
    for (const auto& [name, member] : tree.items()) {
      key(name);
      value(member);
    }
    end_object();
  } else if (tree.is_array()) {
    begin_array();
    for (const auto& element : tree) value(element);
    end_array();
  } else if (tree.is_string()) {
    value(tree.get_ref<const std::string&>());
  } else if (tree.is_boolean()) {
    value(tree.get<bool>());
  } else if (tree.is_number_float()) {
    value(tree.get<double>());
  } else if (tree.is_number()) {
    value(tree.get<std::int64_t>());
  } else {
    null();
  }
}

}  // namespace alidade::io
