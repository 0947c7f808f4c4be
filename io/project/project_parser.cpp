// Reading a project file and its includes (see project_parser.hpp): each line
// goes to the reader its record name registers (record_parsers.hpp).
#include "io/project/project_parser.hpp"

#include "io/files/text_file.hpp"
#include "io/project/parse_state.hpp"
#include "io/project/quantity.hpp"
#include "io/project/record.hpp"
#include "io/project/record_parsers.hpp"
#include "io/project/reference_resolver.hpp"
#include "io/project/tokenizer.hpp"
#include "io/project/trajectory_attachment.hpp"

#include <algorithm>
#include <cstring>
#include <span>
#include <vector>

namespace alidade::io {

namespace {

constexpr std::size_t kMaxIncludeDepth = 32;

// Every record but `include`: the tables of the reader files, the most
// frequent records first.
std::vector<RecordReader> all_records() {
  std::vector<RecordReader> all;
  for (const std::span<const RecordReader> file :
       {observation_records(), point_records(), sensor_records(), setting_records(),
        estimate_records(), datum_records(), calibration_records(), trajectory_records()})
    all.insert(all.end(), file.begin(), file.end());
  return all;
}

// The records whose readers make room ahead (RecordReader::reserve), one
// entry per reserve function with the names of its records.
struct Reservation {
  void (*reserve)(ParseState& state, std::size_t count);
  std::vector<std::string_view> names;
};

std::vector<Reservation> reservations(const std::vector<RecordReader>& readers) {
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

// Makes room for the records of `text` that come by the million at once, so
// that they are not moved again and again as the vectors grow.
void reserve_records(std::string_view text, const std::vector<Reservation>& reservations,
                     ParseState& state) {
  std::vector<std::size_t> counts(reservations.size(), 0);
  const auto starts = [](std::string_view line, std::string_view word) {
    return line.size() > word.size() && line.starts_with(word) &&
           (line[word.size()] == ' ' || line[word.size()] == '\t');
  };
  const auto count_line = [&](std::string_view line) {
    for (std::size_t r = 0; r < reservations.size(); ++r)
      for (const std::string_view name : reservations[r].names)
        if (starts(line, name)) return void(++counts[r]);
  };
  while (!text.empty()) {
    const std::size_t start = text.find_first_not_of(" \t");
    if (start == std::string_view::npos) break;
    text.remove_prefix(start);
    const auto* newline = static_cast<const char*>(std::memchr(text.data(), '\n', text.size()));
    const std::size_t length =
        newline ? static_cast<std::size_t>(newline - text.data()) : text.size();
    count_line(text.substr(0, length));
    text.remove_prefix(newline ? length + 1 : length);
  }
  for (std::size_t r = 0; r < reservations.size(); ++r) reservations[r].reserve(state, counts[r]);
}

class ProjectReader {
 public:
  explicit ProjectReader(const IncludeReader& read_include) : read_include_(read_include) {}

  // Reads one file with the default units in force where it is included.
  void read_file(std::string name, std::string text, Units units) {
    const std::string& file = state_.file_names.emplace_back(std::move(name));
    include_stack_.push_back(file);
    std::string_view rest = state_.texts.emplace_back(std::move(text));
    if (rest.starts_with("\xEF\xBB\xBF")) rest.remove_prefix(3);  // UTF-8 byte order mark
    reserve_records(rest, reservations_, state_);
    int line_number = 0;
    while (!rest.empty()) {
      const auto* newline = static_cast<const char*>(std::memchr(rest.data(), '\n', rest.size()));
      const std::size_t length =
          newline ? static_cast<std::size_t>(newline - rest.data()) : rest.size();
      const std::string_view line = rest.substr(0, length);
      rest.remove_prefix(newline ? length + 1 : length);
      const SourcePosition position{&file, ++line_number};
      tokenize_line(line, position, tokens_);
      if (tokens_.empty()) continue;
      Record record(line, tokens_, position, scratch_);
      ++state_.record_count;
      read_record(record, units);
    }
    include_stack_.pop_back();
  }

  models::Block finish(const std::string& top_file) {
    if (state_.record_count == 0) {
      fail(SourcePosition{&top_file, 1}, "empty project: no records (only blanks or comments)");
    }
    apply_exposure_events(state_);
    resolve_references(state_);
    if (state_.calibration) carry_calibration(*state_.calibration, top_file, state_.block);
    attach_trajectories(state_);
    return std::move(state_.block);
  }

 private:
  void read_record(Record& record, Units& units) {
    const std::string_view name = record.name();
    if (name == "include") return read_include(record, units);
    for (const RecordReader& reader : records_) {
      if (reader.name == name) return reader.read(record, units, state_);
    }
    record.fail("unknown record", name);
  }

  void read_include(Record& record, const Units& units) {
    record.expect_fields(1, 1, "include PATH (quote a path with blanks)");
    record.finish();
    const std::string_view argument = record.field(0);
    if (argument.empty()) record.fail("include: empty path", record.name());
    const std::filesystem::path including(*record.position().file);
    const std::string target =
        (including.parent_path() / std::filesystem::path(argument)).lexically_normal().string();
    const auto same = [&](const std::string& open) {
      return std::filesystem::path(open).lexically_normal().string() == target;
    };
    if (std::any_of(include_stack_.begin(), include_stack_.end(), same)) {
      std::string cycle;
      for (const std::string& open : include_stack_) cycle += open + " -> ";
      record.fail("include cycle: " + cycle + target, argument);
    }
    if (include_stack_.size() >= kMaxIncludeDepth) {
      record.fail("includes nested deeper than " + std::to_string(kMaxIncludeDepth), argument);
    }
    if (!read_include_)
      record.fail("include is not available for a project read from memory", argument);
    std::optional<std::string> text = read_include_(target);
    if (!text) record.fail("cannot read included file " + target, argument);
    read_file(target, std::move(*text), units);
  }

  const IncludeReader& read_include_;
  const std::vector<RecordReader> records_ = all_records();
  const std::vector<Reservation> reservations_ = reservations(records_);
  ParseState state_;
  std::vector<std::string> include_stack_;
  std::vector<Token> tokens_;
  RecordScratch scratch_;
};

}  // namespace

models::Block parse_project(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::optional<std::string> text = read_text_file(path);
  if (!text) throw models::InputError({}, "cannot read project file", name);
  const IncludeReader from_disk = [](const std::filesystem::path& included) {
    return read_text_file(included);
  };
  ProjectReader reader(from_disk);
  reader.read_file(name, std::move(*text), Units{});
  return reader.finish(name);
}

models::Block parse_project_text(std::string_view text, const std::string& name,
                                 const IncludeReader& read_include) {
  ProjectReader reader(read_include);
  reader.read_file(name, std::string(text), Units{});
  return reader.finish(name);
}

}  // namespace alidade::io
