// Reading text trajectories (see text_trajectory.hpp).
#include "alidade/io/formats/text_trajectory.hpp"

#include "alidade/io/files/text_file.hpp"
#include "alidade/io/formats/text_columns.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <optional>

namespace alidade::io {

namespace {

// The quantities of an epoch, in the order of `kColumnNames`.
enum Column { time, lat, lon, h, roll, pitch, heading, vn, ve, vd, sn, se, sd, sr, sp, sh, count };

constexpr std::array<std::string_view, count> kColumnNames{
    "time", "lat", "lon",     "h",       "roll",    "pitch",      "heading",     "vn",
    "ve",   "vd",  "sigma_n", "sigma_e", "sigma_d", "sigma_roll", "sigma_pitch", "sigma_heading"};

enum class Dimension { time, angle, length, velocity };

Dimension dimension_of(int column) {
  if (column == time) return Dimension::time;
  if (column == h || (column >= sn && column <= sd)) return Dimension::length;
  if (column >= vn && column <= vd) return Dimension::velocity;
  return Dimension::angle;
}

std::optional<double> unit_scale(Dimension dimension, std::string_view unit) {
  constexpr double deg = std::numbers::pi / 180;
  switch (dimension) {
    case Dimension::time:
      return unit == "s" ? std::optional(1.0) : std::nullopt;
    case Dimension::velocity:
      return unit == "m/s" ? std::optional(1.0) : std::nullopt;
    case Dimension::length:
      if (unit == "m") return 1.0;
      if (unit == "cm") return 0.01;
      if (unit == "mm") return 0.001;
      return std::nullopt;
    case Dimension::angle:
      if (unit == "deg") return deg;
      if (unit == "rad") return 1.0;
      if (unit == "arcsec") return deg / 3600;
      return std::nullopt;
  }
  return std::nullopt;
}

struct Header {
  std::vector<int> column;    // per field of a line: its quantity
  std::vector<double> scale;  // per field: SI units per written unit
  std::array<bool, count> present{};
};

void add_column(std::string_view token, const std::string& name, int line, Header& header) {
  const models::SourceLocation at{name, line};
  const std::size_t open = token.find('[');
  if (open == std::string_view::npos || !token.ends_with("]"))
    throw models::InputError(at, "expected a column as NAME[UNIT], e.g. lat[deg]",
                             std::string(token));
  const std::string_view column_name = token.substr(0, open);
  const std::string_view unit = token.substr(open + 1, token.size() - open - 2);
  int column = 0;
  while (column < count && kColumnNames[static_cast<std::size_t>(column)] != column_name) ++column;
  if (column == count)
    throw models::InputError(at, "unknown trajectory column", std::string(token));
  if (header.present[static_cast<std::size_t>(column)])
    throw models::InputError(at, "column given twice", std::string(token));
  const std::optional<double> scale = unit_scale(dimension_of(column), unit);
  if (!scale)
    throw models::InputError(at, "unknown or wrong unit for the column", std::string(token));
  header.column.push_back(column);
  header.scale.push_back(*scale);
  header.present[static_cast<std::size_t>(column)] = true;
}

void check_header(const Header& header, const std::string& name, int line) {
  for (int c = time; c <= heading; ++c)
    if (!header.present[static_cast<std::size_t>(c)])
      throw models::InputError({name, line}, "the header lacks a required column",
                               std::string(kColumnNames[static_cast<std::size_t>(c)]));
  for (int first : {vn, sn, sr}) {
    const bool a = header.present[static_cast<std::size_t>(first)];
    if (header.present[static_cast<std::size_t>(first + 1)] != a ||
        header.present[static_cast<std::size_t>(first + 2)] != a)
      throw models::InputError({name, line}, "give all three columns of a vector or none",
                               std::string(kColumnNames[static_cast<std::size_t>(first)]));
  }
}

Header parse_header(const std::vector<std::string_view>& fields, const std::string& name,
                    int line) {
  if (fields[0] != "columns")
    throw models::InputError({name, line}, "a text trajectory starts with a `columns` header",
                             std::string(fields[0]));
  Header header;
  for (std::size_t i = 1; i < fields.size(); ++i) add_column(fields[i], name, line, header);
  check_header(header, name, line);
  return header;
}

models::TrajectoryEpoch parse_epoch(const std::vector<std::string_view>& fields,
                                    const Header& header, const std::string& name, int line) {
  if (fields.size() != header.column.size())
    throw models::InputError({name, line}, "expected " + std::to_string(header.column.size()) +
                                               " values as the header names, found " +
                                               std::to_string(fields.size()));
  std::array<double, count> v{};
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const int column = header.column[i];
    v[static_cast<std::size_t>(column)] =
        finite_number(fields[i], name, line, kColumnNames[static_cast<std::size_t>(column)]) *
        header.scale[i];
  }
  models::TrajectoryEpoch e;
  e.t_s = v[time];
  e.position = {v[lat], v[lon], v[h]};
  e.rph_rad = {v[roll], v[pitch], v[heading]};
  if (header.present[vn]) e.v_ned_m_s = Eigen::Vector3d(v[vn], v[ve], v[vd]);
  if (header.present[sn]) e.sigma_ned_m = Eigen::Vector3d(v[sn], v[se], v[sd]);
  if (header.present[sr]) e.sigma_rph_rad = Eigen::Vector3d(v[sr], v[sp], v[sh]);
  if (std::abs(e.position.lat_rad) > std::numbers::pi / 2)
    throw models::InputError({name, line}, "latitude beyond +-90 deg", std::string(fields[0]));
  return e;
}

}  // namespace

models::EpochTrajectory parse_text_trajectory(std::string_view text, const std::string& name) {
  std::optional<Header> header;
  std::vector<models::TrajectoryEpoch> epochs;
  std::vector<int> lines;
  std::vector<std::string_view> fields;
  for_each_line(text, [&](std::string_view line, int number) {
    split_fields(line, fields);
    if (fields.empty()) return;
    if (!header) return void(header = parse_header(fields, name, number));
    models::TrajectoryEpoch e = parse_epoch(fields, *header, name, number);
    if (!epochs.empty() && !(e.t_s > epochs.back().t_s))
      throw models::InputError({name, number},
                               "time does not follow the previous epoch's (times out of order)",
                               std::string(fields[0]));
    epochs.push_back(std::move(e));
    lines.push_back(number);
  });
  if (epochs.size() < 2)
    throw models::InputError(
        {name, lines.empty() ? 1 : lines.back()},
        "a trajectory needs at least 2 epochs, found " + std::to_string(epochs.size()));
  return models::EpochTrajectory(name, std::move(epochs), std::move(lines));
}

models::EpochTrajectory read_text_trajectory(const std::filesystem::path& path,
                                             const std::string& name) {
  const std::optional<std::string> text = read_text_file(path);
  if (!text)
    throw models::InputError({}, "cannot read text trajectory (missing or unreadable)", name);
  return parse_text_trajectory(*text, name);
}

}  // namespace alidade::io
