// Parsers of the records that refer to flight data files: `trajectory FILE
// format=sbet|text [mount=ID sigma.gps= sigma.imu= time_offset= max_gap=]`
// and `events FILE` (docs/project-format.md). They only note the records;
// the files are read after the last project file (trajectory_attachment.hpp).
#include "alidade/io/project/record_parsers.hpp"

#include <filesystem>

namespace alidade::io {

namespace {

// FILE relative to the directory of the project file that names it.
std::string relative_to_project(const Record& record) {
  const std::string_view argument = record.field(0);
  if (argument.empty()) record.fail(std::string(record.name()) + ": empty path", argument);
  const std::filesystem::path including(*record.position().file);
  return (including.parent_path() / std::filesystem::path(argument)).lexically_normal().string();
}

std::optional<Eigen::Vector3d> sigma_vector(Record& record, std::string_view key, Kind kind,
                                            const Units& units) {
  const Token* token = record.key(key);
  if (!token) return std::nullopt;
  const auto v = parse_uniform_vector<3>(token->value, kind, units, record.position());
  for (const double component : v)
    if (!(component > 0)) record.fail("trajectory: expected sigma > 0", token->text);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

TrajectoryFormat format_key(Record& record) {
  const Token* format = record.key("format");
  if (!format) record.fail("trajectory: missing key format=sbet|text", record.field(0));
  if (format->value == "sbet") return TrajectoryFormat::sbet;
  if (format->value == "text") return TrajectoryFormat::text;
  record.fail("trajectory: unknown format, expected sbet or text", format->text);
}

void read_trajectory(Record& record, const Units& units, ParseState& state) {
  record.expect_fields(1, 1,
                       "trajectory FILE format=sbet|text [mount=ID sigma.gps= sigma.imu= "
                       "time_offset= max_gap=]");
  TrajectoryRecord& trajectory = state.trajectories.emplace_back();
  trajectory.where = record.position();
  trajectory.path = relative_to_project(record);
  trajectory.format = format_key(record);
  if (const Token* mount = record.key("mount")) {
    check_id(mount->value, record.position());
    trajectory.mount = mount->value;
  }
  trajectory.sigma_gps_m = sigma_vector(record, "sigma.gps", Kind::length, units);
  trajectory.sigma_imu_rad = sigma_vector(record, "sigma.imu", Kind::angle, units);
  if (const Token* offset = record.key("time_offset"))
    trajectory.time_offset_s = parse_quantity(offset->value, Kind::time, units, record.position());
  if (const Token* gap = record.key("max_gap")) {
    trajectory.max_gap_s = parse_quantity(gap->value, Kind::time, units, record.position());
    if (!(trajectory.max_gap_s > 0)) record.fail("trajectory: expected max_gap > 0", gap->text);
  }
  record.finish();
}

void read_events(Record& record, const Units&, ParseState& state) {
  record.expect_fields(1, 1, "events FILE");
  record.finish();
  state.events.push_back({relative_to_project(record), record.position()});
}

}  // namespace

std::span<const RecordReader> trajectory_records() {
  static const RecordReader readers[] = {
      {"trajectory", [](Record& r, Units& u, ParseState& s) { read_trajectory(r, u, s); }},
      {"events", [](Record& r, Units& u, ParseState& s) { read_events(r, u, s); }},
  };
  return readers;
}

}  // namespace alidade::io
