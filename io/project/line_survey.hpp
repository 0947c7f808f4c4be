// One pass over the text of a project file before its records are read
// (project_parser.cpp): how many of each record that makes room ahead
// (RecordReader::reserve) the file holds, and the runs of independent
// records (RecordReader::independent) long enough to be read on several
// threads (record_runs.hpp).
//
// A line is classified by its first word as the tokenizer splits it: after
// leading spaces and tabs, a record name followed by a space or a tab. A
// line that is empty after them or starts with `#` holds no record. A run
// is a stretch of consecutive lines, each an independent record or holding
// no record, with at least `min_run_lines` lines; any other line (another
// record, a line the tokenizer may reject, a CR-only line) ends it, and is
// read in order as usual. Internal to io.
#pragma once

#include "alidade/io/project/record_parsers.hpp"

#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

namespace alidade::io {

// The records whose readers make room ahead, one entry per reserve function
// with the names of its records.
struct Reservation {
  void (*reserve)(ParseState& state, std::size_t count);
  std::vector<std::string_view> names;
};

std::vector<Reservation> reservations(std::span<const RecordReader> readers);
// The names of the independent records.
std::vector<std::string_view> independent_names(std::span<const RecordReader> readers);

// A run of lines of the surveyed text: bytes [begin, end) (end is one past
// the '\n' of its last line, or the text's end), its first line's number
// (1-based, from the text's start) and its line count; `marks` are the
// (byte offset, line number) of every kRunMarkLines-th line after its first,
// where the run may be cut into chunks.
struct LineRun {
  struct Mark {
    std::size_t offset;
    int line;
  };
  std::size_t begin = 0, end = 0;
  int first_line = 0;
  int line_count = 0;
  std::vector<Mark> marks;
};

inline constexpr int kRunMarkLines = 1024;

struct LineSurvey {
  std::vector<std::size_t> counts;  // per reservation
  std::vector<LineRun> runs;        // in file order, none when min_run_lines is 0
};

// Surveys `text`, a large one in pieces on `threads` threads (the same
// survey as on one).
LineSurvey survey_lines(std::string_view text, const std::vector<Reservation>& reservations,
                        std::span<const std::string_view> independent, int min_run_lines,
                        int threads = 1);

// Makes room in `state` for the records `survey` counted.
void reserve_records(const LineSurvey& survey, const std::vector<Reservation>& reservations,
                     ParseState& state);

}  // namespace alidade::io
