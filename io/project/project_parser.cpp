// Reading a project file and its includes (see project_parser.hpp): each line
// goes to the reader its record name registers (record_parsers.hpp); on
// several threads, long runs of independent records go to read_run
// (record_runs.hpp) instead.
#include "alidade/io/project/project_parser.hpp"

#include "alidade/io/files/text_file.hpp"
#include "alidade/io/project/line_survey.hpp"
#include "alidade/io/project/parse_state.hpp"
#include "alidade/io/project/quantity.hpp"
#include "alidade/io/project/record.hpp"
#include "alidade/io/project/record_parsers.hpp"
#include "alidade/io/project/record_runs.hpp"
#include "alidade/io/project/reference_resolver.hpp"
#include "alidade/io/project/tokenizer.hpp"
#include "alidade/io/project/trajectory_attachment.hpp"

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

class ProjectReader {
 public:
  ProjectReader(const IncludeReader& read_include, int threads)
      : read_include_(read_include), threads_(threads) {
    state_.threads = threads;
  }

  // Reads one file with the default units in force where it is included.
  void read_file(std::string name, std::string text, Units units) {
    const std::string& file = state_.file_names.emplace_back(std::move(name));
    include_stack_.push_back(file);
    std::string_view rest = state_.texts.emplace_back(std::move(text));
    if (rest.starts_with("\xEF\xBB\xBF")) rest.remove_prefix(3);  // UTF-8 byte order mark
    const LineSurvey survey = survey_lines(rest, reservations_, independent_,
                                           threads_ > 1 ? kMinParallelRunLines : 0, threads_);
    reserve_records(survey, reservations_, state_);
    const std::string_view whole = rest;
    auto run = survey.runs.begin();
    int line_number = 0;
    while (!rest.empty()) {
      if (run != survey.runs.end() && rest.data() == whole.data() + run->begin) {
        read_run(whole, *run, file, units, records_, reservations_, threads_, state_);
        rest.remove_prefix(run->end - run->begin);
        line_number += run->line_count;
        ++run;
        continue;
      }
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
  const int threads_;
  const std::vector<RecordReader> records_ = all_records();
  const std::vector<Reservation> reservations_ = reservations(records_);
  const std::vector<std::string_view> independent_ = independent_names(records_);
  ParseState state_;
  std::vector<std::string> include_stack_;
  std::vector<Token> tokens_;
  RecordScratch scratch_;
};

}  // namespace

models::Block parse_project(const std::filesystem::path& path, int threads) {
  const std::string name = path.string();
  std::optional<std::string> text = read_text_file(path);
  if (!text) throw models::InputError({}, "cannot read project file", name);
  const IncludeReader from_disk = [](const std::filesystem::path& included) {
    return read_text_file(included);
  };
  ProjectReader reader(from_disk, threads);
  reader.read_file(name, std::move(*text), Units{});
  return reader.finish(name);
}

models::Block parse_project_text(std::string_view text, const std::string& name,
                                 const IncludeReader& read_include, int threads) {
  ProjectReader reader(read_include, threads);
  reader.read_file(name, std::string(text), Units{});
  return reader.finish(name);
}

}  // namespace alidade::io
