// Numbers, quantities and vectors of the project format (docs/project-format.md, "Conventions"
// section 1), converted to SI units (m, rad, s, m/s, rad/s).
//
//  - A number is decimal with an optional exponent and an optional leading
//    sign (`+` or `-`). NaN, infinities and values out of the double range
//    are errors.
//  - A quantity is a number followed directly by a unit of its kind, or by
//    nothing, when the default unit of that kind applies (`units` record):
//      length, image length   m cm mm um
//      angle                  deg gon rad mrad arcsec arcmin
//      time                   s
//      velocity               LENGTH/s, e.g. cm/s    (default: length unit per s)
//      angular rate           ANGLE/s, e.g. arcsec/s (default: angle unit per s)
//    Plain numbers (ratios, Brown coefficients in image units^-n) take no unit.
//  - An angle may be written D:M:S: integer degrees, integer minutes 0..59,
//    seconds 0 <= S < 60, one sign in front for the whole angle
//    (`-0:04:25.57` is -(4' 25.57")). D:M:S takes no unit.
//  - `-` means "not observed", where the caller allows it.
//  - A vector is comma separated, without blanks. A single value stands for
//    every component. Otherwise there is one value per component, and the
//    unit written on the last component of a kind applies to every component
//    of that kind written without one: `0.05,0.05,0.10m` is all metres; in
//    `eo=X,Y,Z,om,ph,ka`, `1,2,3m,0,0,90deg` gives metres and degrees, and
//    `1,2,3,0,0,90deg` leaves X, Y, Z in the default length unit.
#pragma once

#include "alidade/io/project/source_position.hpp"

#include <array>
#include <cstddef>
#include <numbers>
#include <optional>
#include <span>
#include <string_view>

namespace alidade::io {

enum class Kind {
  length,  // object space
  image,   // image space
  angle,
  time,
  velocity,
  angular_rate,
  ratio,        // plain number
  per_image_1,  // plain number in image units^-1 (p1, p2)
  per_image_2,  // image units^-2 (k1)
  per_image_4,  // image units^-4 (k2)
  per_image_6,  // image units^-6 (k3)
};

// Default units of the `units` record, as SI factors.
struct Units {
  double length_m = 1.0;
  double image_m = 1e-3;
  double angle_rad = std::numbers::pi / 180.0;
  double time_s = 1.0;
};

// SI factor of a unit name, or nullopt when it is not a unit of that family.
std::optional<double> length_unit_m(std::string_view unit);
std::optional<double> angle_unit_rad(std::string_view unit);
std::optional<double> time_unit_s(std::string_view unit);

double parse_number(std::string_view text, const SourcePosition& position);
int parse_integer(std::string_view text, const SourcePosition& position);

// A quantity in SI units; `-` is an error.
double parse_quantity(std::string_view text, Kind kind, const Units& units,
                      const SourcePosition& position);
// A quantity in SI units, or nullopt for `-`.
std::optional<double> parse_observed_quantity(std::string_view text, Kind kind, const Units& units,
                                              const SourcePosition& position);

inline constexpr std::size_t kMaxVectorSize = 16;

// A vector with one component per entry of `kinds`, written into `values`
// (of the same size); `-` components are nullopt when `allow_missing`,
// otherwise errors.
void parse_vector(std::string_view text, std::span<const Kind> kinds, const Units& units,
                  const SourcePosition& position, bool allow_missing,
                  std::span<std::optional<double>> values);

// A vector of N components of one kind, none missing.
template <std::size_t N>
std::array<double, N> parse_uniform_vector(std::string_view text, Kind kind, const Units& units,
                                           const SourcePosition& position) {
  std::array<Kind, N> kinds;
  kinds.fill(kind);
  std::array<std::optional<double>, N> values;
  parse_vector(text, kinds, units, position, false, values);
  std::array<double, N> result;
  for (std::size_t i = 0; i < N; ++i) result[i] = *values[i];
  return result;
}

}  // namespace alidade::io
