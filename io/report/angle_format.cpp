// Angles in D M S and arc-seconds for reports (see angle_format.hpp).
#include "alidade/io/report/angle_format.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace alidade::io {

std::string format_dms(double angle_rad, int second_decimals) {
  if (second_decimals < 0 || second_decimals > 9)
    throw std::invalid_argument("format_dms: second_decimals must be 0..9");
  if (!std::isfinite(angle_rad)) return fmt::format("{}", angle_rad);
  const double arcsec = arcsec_from_rad(angle_rad);
  const std::int64_t scale = static_cast<std::int64_t>(std::pow(10.0, second_decimals));
  // Units of 10^-decimals arc-seconds, rounded once.
  const std::int64_t units = std::llround(std::fabs(arcsec) * static_cast<double>(scale));
  const std::int64_t per_minute = 60 * scale, per_degree = 3600 * scale;
  const std::int64_t degrees = units / per_degree;
  const std::int64_t minutes = (units % per_degree) / per_minute;
  const std::int64_t seconds_units = units % per_minute;
  const char* sign = (arcsec < 0 && units != 0) ? "-" : "";
  const std::string seconds =
      second_decimals == 0
          ? fmt::format("{}", seconds_units)
          : fmt::format("{}.{:0{}}", seconds_units / scale, seconds_units % scale, second_decimals);
  return fmt::format("{}{}° {}' {}\"", sign, degrees, minutes, seconds);
}

std::string format_arcsec(double angle_rad, int decimals) {
  return fmt::format("{:.{}f}\"", arcsec_from_rad(angle_rad), decimals);
}

}  // namespace alidade::io
