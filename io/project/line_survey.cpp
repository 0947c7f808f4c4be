// The survey of a file's lines before they are read; see line_survey.hpp.
#include "io/project/line_survey.hpp"

#include <algorithm>
#include <cstring>

namespace alidade::io {

namespace {

// The first word of `line` (leading blanks removed) when a space or a tab
// follows it, else empty: a record name as the tokenizer will split it.
std::string_view first_word(std::string_view line) {
  std::size_t end = 0;
  while (end < line.size() && line[end] != ' ' && line[end] != '\t') ++end;
  return end < line.size() ? line.substr(0, end) : std::string_view();
}

bool is_any(std::string_view word, std::span<const std::string_view> names) {
  return std::find(names.begin(), names.end(), word) != names.end();
}

// Counts a line whose first word is `word` for the reservation of its record.
void count_word(std::string_view word, const std::vector<Reservation>& reservations,
                std::vector<std::size_t>& counts) {
  for (std::size_t r = 0; r < reservations.size(); ++r) {
    if (is_any(word, reservations[r].names)) return void(++counts[r]);
  }
}

// The run being gathered while the survey walks the lines.
class RunBuilder {
 public:
  RunBuilder(int min_run_lines, std::vector<LineRun>& runs)
      : min_run_lines_(min_run_lines), runs_(runs) {}

  void add(std::size_t offset, std::size_t end, int line) {
    if (current_.line_count == 0) {
      current_.begin = offset;
      current_.first_line = line;
    } else if (current_.line_count % kRunMarkLines == 0) {
      current_.marks.push_back({offset, line});
    }
    current_.end = end;
    ++current_.line_count;
  }

  void close() {
    if (min_run_lines_ > 0 && current_.line_count >= min_run_lines_) {
      runs_.push_back(std::move(current_));
    }
    current_ = LineRun{};
  }

 private:
  int min_run_lines_;
  std::vector<LineRun>& runs_;
  LineRun current_;
};

}  // namespace

std::vector<Reservation> reservations(std::span<const RecordReader> readers) {
  std::vector<Reservation> out;
  for (const RecordReader& reader : readers) {
    if (!reader.reserve) continue;
    const auto same = [&](const Reservation& r) { return r.reserve == reader.reserve; };
    auto found = std::find_if(out.begin(), out.end(), same);
    if (found == out.end()) found = out.insert(out.end(), {reader.reserve, {}});
    found->names.push_back(reader.name);
  }
  return out;
}

std::vector<std::string_view> independent_names(std::span<const RecordReader> readers) {
  std::vector<std::string_view> names;
  for (const RecordReader& reader : readers) {
    if (reader.independent) names.push_back(reader.name);
  }
  return names;
}

LineSurvey survey_lines(std::string_view text, const std::vector<Reservation>& reservations,
                        std::span<const std::string_view> independent, int min_run_lines) {
  LineSurvey survey;
  survey.counts.assign(reservations.size(), 0);
  RunBuilder run(min_run_lines, survey.runs);
  std::size_t offset = 0;
  for (int line_number = 1; offset < text.size(); ++line_number) {
    const auto* newline =
        static_cast<const char*>(std::memchr(text.data() + offset, '\n', text.size() - offset));
    const std::size_t end = newline ? static_cast<std::size_t>(newline - text.data()) : text.size();
    std::string_view line = text.substr(offset, end - offset);
    while (!line.empty() && (line.front() == ' ' || line.front() == '\t')) line.remove_prefix(1);
    const std::string_view word = first_word(line);
    if (!word.empty()) count_word(word, reservations, survey.counts);
    const std::size_t next = newline ? end + 1 : end;
    if (min_run_lines > 0) {
      if (line.empty() || line.front() == '#' || (!word.empty() && is_any(word, independent)))
        run.add(offset, next, line_number);
      else
        run.close();
    }
    offset = next;
  }
  run.close();
  return survey;
}

void reserve_records(const LineSurvey& survey, const std::vector<Reservation>& reservations,
                     ParseState& state) {
  for (std::size_t r = 0; r < reservations.size(); ++r) {
    reservations[r].reserve(state, survey.counts[r]);
  }
}

}  // namespace alidade::io
