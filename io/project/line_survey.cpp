// The survey of a file's lines before they are read; see line_survey.hpp.
#include "alidade/io/project/line_survey.hpp"

#include <algorithm>
#include <cstring>
#include <thread>

namespace alidade::io {

namespace {

// Texts shorter than this are surveyed on one thread.
constexpr std::size_t kBytesPerSurveyThread = std::size_t{1} << 20;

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

// The run being gathered while the survey walks the lines of a piece. A
// run shorter than min_run_lines is dropped unless it starts at the piece's
// first line or ends at its last: it may continue in the next piece.
class RunBuilder {
 public:
  RunBuilder(int min_run_lines, std::size_t piece_begin, std::vector<LineRun>& runs)
      : min_run_lines_(min_run_lines), piece_begin_(piece_begin), runs_(runs) {}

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

  void close(bool at_piece_end) {
    const bool open_ended = at_piece_end || current_.begin == piece_begin_;
    if (current_.line_count > 0 && (open_ended || current_.line_count >= min_run_lines_)) {
      runs_.push_back(std::move(current_));
    }
    current_ = LineRun{};
  }

 private:
  int min_run_lines_;
  std::size_t piece_begin_;
  std::vector<LineRun>& runs_;
  LineRun current_;
};

// The survey of the lines in bytes [begin, end) of `text`, numbered from 1
// at `begin`, and their number.
struct PieceSurvey {
  LineSurvey survey;
  int lines = 0;
};

PieceSurvey survey_piece(std::string_view text, std::size_t begin, std::size_t end,
                         const std::vector<Reservation>& reservations,
                         std::span<const std::string_view> independent, int min_run_lines) {
  PieceSurvey piece;
  piece.survey.counts.assign(reservations.size(), 0);
  RunBuilder run(min_run_lines, begin, piece.survey.runs);
  std::size_t offset = begin;
  while (offset < end) {
    const auto* newline =
        static_cast<const char*>(std::memchr(text.data() + offset, '\n', end - offset));
    const std::size_t stop = newline ? static_cast<std::size_t>(newline - text.data()) : end;
    std::string_view line = text.substr(offset, stop - offset);
    while (!line.empty() && (line.front() == ' ' || line.front() == '\t')) line.remove_prefix(1);
    const std::string_view word = first_word(line);
    if (!word.empty()) count_word(word, reservations, piece.survey.counts);
    const std::size_t next = newline ? stop + 1 : stop;
    ++piece.lines;
    if (min_run_lines > 0) {
      if (line.empty() || line.front() == '#' || (!word.empty() && is_any(word, independent)))
        run.add(offset, next, piece.lines);
      else
        run.close(false);
    }
    offset = next;
  }
  if (min_run_lines > 0) run.close(true);
  return piece;
}

// The pieces' bytes: `count` pieces of about equal size, cut after a '\n'.
std::vector<std::size_t> piece_bounds(std::string_view text, int count) {
  std::vector<std::size_t> bounds{0};
  for (int k = 1; k < count; ++k) {
    const std::size_t target = std::max(bounds.back(), text.size() * k / count);
    const std::size_t newline = text.find('\n', target);
    if (newline == std::string_view::npos) break;
    bounds.push_back(newline + 1);
  }
  bounds.push_back(text.size());
  return bounds;
}

// Appends a piece's survey, its lines numbered after the `line_base` lines
// before it; a run that starts where the last one ends continues it.
void append_piece(PieceSurvey& piece, int line_base, LineSurvey& survey) {
  for (std::size_t r = 0; r < survey.counts.size(); ++r) survey.counts[r] += piece.survey.counts[r];
  for (LineRun& run : piece.survey.runs) {
    run.first_line += line_base;
    for (LineRun::Mark& mark : run.marks) mark.line += line_base;
    if (survey.runs.empty() || survey.runs.back().end != run.begin) {
      survey.runs.push_back(std::move(run));
      continue;
    }
    LineRun& last = survey.runs.back();
    last.marks.push_back({run.begin, run.first_line});
    last.marks.insert(last.marks.end(), run.marks.begin(), run.marks.end());
    last.end = run.end;
    last.line_count += run.line_count;
  }
}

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
                        std::span<const std::string_view> independent, int min_run_lines,
                        int threads) {
  const int pieces = text.size() < kBytesPerSurveyThread ? 1 : std::max(1, threads);
  const std::vector<std::size_t> bounds = piece_bounds(text, pieces);
  std::vector<PieceSurvey> surveys(bounds.size() - 1);
  {
    std::vector<std::jthread> helpers;
    const auto survey = [&](std::size_t k) {
      surveys[k] =
          survey_piece(text, bounds[k], bounds[k + 1], reservations, independent, min_run_lines);
    };
    for (std::size_t k = 1; k < surveys.size(); ++k) helpers.emplace_back(survey, k);
    survey(0);
  }
  LineSurvey survey;
  survey.counts.assign(reservations.size(), 0);
  int line_base = 0;
  for (PieceSurvey& piece : surveys) {
    append_piece(piece, line_base, survey);
    line_base += piece.lines;
  }
  std::erase_if(survey.runs, [&](const LineRun& run) { return run.line_count < min_run_lines; });
  return survey;
}

void reserve_records(const LineSurvey& survey, const std::vector<Reservation>& reservations,
                     ParseState& state) {
  for (std::size_t r = 0; r < reservations.size(); ++r) {
    reservations[r].reserve(state, survey.counts[r]);
  }
}

}  // namespace alidade::io
