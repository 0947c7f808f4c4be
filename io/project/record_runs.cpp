// A run of independent records read in chunks on several threads; see
// record_runs.hpp.
#include "alidade/io/project/record_runs.hpp"

#include "alidade/base/huge_pages.hpp"
#include "alidade/io/project/record.hpp"
#include "alidade/io/project/tokenizer.hpp"

#include <algorithm>
#include <cstring>
#include <exception>
#include <thread>

namespace alidade::io {

namespace {

// One chunk of a run: its lines, the number of its first line, what was read
// of it and the error that stopped it.
struct Chunk {
  std::string_view text;
  int first_line = 0;
  ParseState state;
  std::exception_ptr error;
};

const RecordReader& reader_of(std::span<const RecordReader> readers, std::string_view name) {
  return *std::find_if(readers.begin(), readers.end(),
                       [&](const RecordReader& reader) { return reader.name == name; });
}

// Reads the chunk's lines into `target` as ProjectReader::read_file does;
// the survey made sure that each names an independent record or holds none.
void read_lines(const Chunk& chunk, const std::string& file, Units units,
                std::span<const RecordReader> readers, ParseState& target) {
  std::vector<Token> tokens;
  RecordScratch scratch;
  std::string_view rest = chunk.text;
  int line_number = chunk.first_line;
  while (!rest.empty()) {
    const auto* newline = static_cast<const char*>(std::memchr(rest.data(), '\n', rest.size()));
    const std::size_t length =
        newline ? static_cast<std::size_t>(newline - rest.data()) : rest.size();
    const std::string_view line = rest.substr(0, length);
    rest.remove_prefix(newline ? length + 1 : length);
    const SourcePosition position{&file, line_number++};
    tokenize_line(line, position, tokens);
    if (tokens.empty()) continue;
    Record record(line, tokens, position, scratch);
    ++target.record_count;
    reader_of(readers, record.name()).read(record, units, target);
  }
}

// The first chunk, read straight into the parse's state (which has made
// room for the whole file), as line by line.
void read_first_chunk(Chunk& chunk, const std::string& file, const Units& units,
                      std::span<const RecordReader> readers, ParseState& state) {
  try {
    read_lines(chunk, file, units, readers, state);
  } catch (...) {
    chunk.error = std::current_exception();
  }
}

// A later chunk, into a state of its own with room for its records; all its
// images wait for the reference resolver.
void read_later_chunk(Chunk& chunk, const std::string& file, const Units& units,
                      std::span<const RecordReader> readers,
                      const std::vector<Reservation>& reservations) {
  try {
    const LineSurvey survey = survey_lines(chunk.text, reservations, {}, 0);
    reserve_records(survey, reservations, chunk.state);
    base::reserve_advised(chunk.state.forward_images, chunk.state.block.images.capacity());
    read_lines(chunk, file, units, readers, chunk.state);
  } catch (...) {
    chunk.error = std::current_exception();
  }
}

// The chunk's points, declared in `state` in file order.
void append_points(Chunk& chunk, const std::string& file, ParseState& state) {
  const std::vector<std::string_view> ids = chunk.state.points.ids_by_value();
  for (std::size_t p = 0; p < ids.size(); ++p) {
    models::Point& point = chunk.state.block.points[p];
    declare(state.points, ids[p], state.block.points, "point",
            SourcePosition{&file, point.where.line});
    state.block.points.push_back(std::move(point));
  }
}

// The chunk's image observations; a point the chunk resolved is one of its
// own, now from `point_base` on. Photos are never declared in a run, so
// every image waits for the reference resolver.
void append_images(Chunk& chunk, int point_base, ParseState& state) {
  const std::size_t image_base = state.block.images.size();
  for (models::ImageObservation& image : chunk.state.block.images) {
    if (image.point >= 0) image.point += point_base;
    state.block.images.push_back(std::move(image));
  }
  for (const ParseState::ForwardImage& forward : chunk.state.forward_images) {
    base::push_back_advised(state.forward_images,
                            {image_base + forward.image, forward.photo, forward.point});
  }
}

void append_chunk(Chunk& chunk, const std::string& file, ParseState& state) {
  const auto point_base = static_cast<int>(state.block.points.size());
  append_points(chunk, file, state);
  append_images(chunk, point_base, state);
  state.record_count += chunk.state.record_count;
  if (chunk.error) std::rethrow_exception(chunk.error);
}

// The run cut at its marks into at most `count` chunks of about equal bytes.
std::vector<Chunk> cut(std::string_view text, const LineRun& run, int count) {
  std::vector<Chunk> chunks(static_cast<std::size_t>(count));
  std::size_t begin = run.begin;
  int line = run.first_line;
  auto mark = run.marks.begin();
  std::size_t used = 0;
  while (used < chunks.size()) {
    const std::size_t target = run.begin + (run.end - run.begin) * (used + 1) / chunks.size();
    while (mark != run.marks.end() && mark->offset < target) ++mark;
    const bool last = used + 1 == chunks.size() || mark == run.marks.end();
    const std::size_t end = last ? run.end : mark->offset;
    chunks[used].text = text.substr(begin, end - begin);
    chunks[used++].first_line = line;
    if (last) break;
    begin = end;
    line = mark->line;
  }
  chunks.resize(used);
  return chunks;
}

}  // namespace

void read_run(std::string_view text, const LineRun& run, const std::string& file,
              const Units& units, std::span<const RecordReader> readers,
              const std::vector<Reservation>& reservations, int threads, ParseState& state) {
  std::vector<Chunk> chunks = cut(text, run, threads);
  {
    std::vector<std::jthread> helpers;
    for (std::size_t c = 1; c < chunks.size(); ++c) {
      helpers.emplace_back(
          [&, c] { read_later_chunk(chunks[c], file, units, readers, reservations); });
    }
    read_first_chunk(chunks[0], file, units, readers, state);
  }
  if (chunks[0].error) std::rethrow_exception(chunks[0].error);
  std::size_t forward = state.forward_images.size();
  for (std::size_t c = 1; c < chunks.size(); ++c) forward += chunks[c].state.forward_images.size();
  base::reserve_advised(state.forward_images, forward);
  for (std::size_t c = 1; c < chunks.size(); ++c) append_chunk(chunks[c], file, state);
}

}  // namespace alidade::io
