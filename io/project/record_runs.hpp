// Reading a run of independent records (line_survey.hpp) on several threads,
// with the result and the first error exactly those of reading it line by
// line.
//
// The run is cut at line boundaries (its marks) into one chunk per thread,
// each read with the same readers, the units in force at the run and the
// exact file:line of every line. The first chunk is read straight into
// `state`, as line by line; each later one into a ParseState of its own,
// stopping at its first error. The later chunks are then appended to
// `state` in file order: each point declared in turn (a duplicate of an
// identifier of an earlier chunk fails at its own line, naming the first
// declaration, as it would have line by line), then the chunk's image
// observations, left to the reference resolver with their photo and point
// identifiers. A chunk's error is thrown once the chunks before it, and its
// own points before the error, are appended, so the error reported is the
// first in file order. Internal to io.
#pragma once

#include "alidade/io/project/line_survey.hpp"
#include "alidade/io/project/parse_state.hpp"
#include "alidade/io/project/quantity.hpp"
#include "alidade/io/project/record_parsers.hpp"

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace alidade::io {

// The fewest lines of a run read on several threads: shorter runs are read
// line by line, where starting threads would cost more than they save.
inline constexpr int kMinParallelRunLines = 16384;

// Reads `run` of `text` (the surveyed text of `file`) on `threads` threads
// (at least 2) into `state`.
void read_run(std::string_view text, const LineRun& run, const std::string& file,
              const Units& units, std::span<const RecordReader> readers,
              const std::vector<Reservation>& reservations, int threads, ParseState& state);

}  // namespace alidade::io
