// Reading exposure events (see events_file.hpp).
#include "alidade/io/formats/events_file.hpp"

#include "alidade/io/files/text_file.hpp"
#include "alidade/io/formats/text_columns.hpp"

#include <optional>
#include <unordered_map>

namespace alidade::io {

namespace {

// The seconds to add to the file's times for GPS time, from its time_system line.
double time_system_offset(const std::vector<std::string_view>& fields, const std::string& name,
                          int line) {
  const models::SourceLocation at{name, line};
  if (fields[0] != "time_system")
    throw models::InputError(at,
                             "an events file starts with `time_system gps` or "
                             "`time_system utc leap_seconds=N`",
                             std::string(fields[0]));
  if (fields.size() == 2 && fields[1] == "gps") return 0;
  if (fields.size() == 3 && fields[1] == "utc" && fields[2].starts_with("leap_seconds="))
    return finite_number(fields[2].substr(13), name, line, "leap_seconds");
  throw models::InputError(at, "unknown time system: expected `gps` or `utc leap_seconds=N`",
                           std::string(fields.size() > 1 ? fields[1] : fields[0]));
}

}  // namespace

std::vector<ExposureEvent> parse_events(std::string_view text, const std::string& name) {
  std::vector<ExposureEvent> events;
  std::optional<double> offset_s;
  std::unordered_map<std::string, int> first_line;
  std::vector<std::string_view> fields;
  for_each_line(text, [&](std::string_view line, int number) {
    split_fields(line, fields);
    if (fields.empty()) return;
    if (!offset_s) return void(offset_s = time_system_offset(fields, name, number));
    if (fields.size() != 2)
      throw models::InputError({name, number}, "expected PHOTO_ID TIME (two fields)",
                               std::string(line));
    ExposureEvent& event = events.emplace_back();
    event.photo = std::string(fields[0]);
    event.t_gps_s = finite_number(fields[1], name, number, "an exposure time in s") + *offset_s;
    event.line = number;
    const auto [it, inserted] = first_line.emplace(event.photo, number);
    if (!inserted)
      throw models::InputError({name, number},
                               "photo listed twice, first at line " + std::to_string(it->second),
                               event.photo);
  });
  if (!offset_s) throw models::InputError({name, 1}, "empty events file: no time_system line");
  return events;
}

std::vector<ExposureEvent> read_events_file(const std::filesystem::path& path,
                                            const std::string& name) {
  const std::optional<std::string> text = read_text_file(path);
  if (!text) throw models::InputError({}, "cannot read events file (missing or unreadable)", name);
  return parse_events(*text, name);
}

}  // namespace alidade::io
