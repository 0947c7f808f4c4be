// Field splitting and number reading for the text formats (see text_columns.hpp).
#include "alidade/io/formats/text_columns.hpp"

#include "alidade/models/input_error.hpp"

#include <charconv>
#include <cmath>

namespace alidade::io {

void split_fields(std::string_view line, std::vector<std::string_view>& fields) {
  line = line.substr(0, line.find('#'));
  fields.clear();
  std::size_t i = 0;
  while (true) {
    i = line.find_first_not_of(" \t", i);
    if (i == std::string_view::npos) break;
    const std::size_t end = line.find_first_of(" \t", i);
    fields.push_back(line.substr(i, end == std::string_view::npos ? end : end - i));
    if (end == std::string_view::npos) break;
    i = end;
  }
}

double finite_number(std::string_view field, const std::string& name, int line,
                     std::string_view what) {
  double value = 0;
  const char* end = field.data() + field.size();
  const auto [ptr, error] = std::from_chars(field.data(), end, value);
  if (error != std::errc() || ptr != end || !std::isfinite(value))
    throw models::InputError({name, line}, "expected " + std::string(what) + " as a finite number",
                             std::string(field));
  return value;
}

}  // namespace alidade::io
