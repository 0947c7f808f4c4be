// Splitting a line of a whitespace-separated text file into fields and
// reading a finite number from one, for the trajectory and events readers.
// Internal to io/formats.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace alidade::io {

// The blank-separated fields of `line` before a `#` comment, into `fields`
// (cleared first; reused from line to line, so that reading allocates
// nothing per line once it has grown).
void split_fields(std::string_view line, std::vector<std::string_view>& fields);

// The finite number `field`; throws models::InputError at name:line otherwise.
double finite_number(std::string_view field, const std::string& name, int line,
                     std::string_view what);

// Calls visit(line_text, line_number) for each line of `text` (CRLF accepted).
template <class Visit>
void for_each_line(std::string_view text, Visit&& visit) {
  int number = 0;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    visit(line, ++number);
    text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
  }
}

}  // namespace alidade::io
