// Command-line units of a named parameter; see parameter_units.hpp.
#include "alidade/io/report/parameter_units.hpp"

#include "alidade/io/project/parameter_components.hpp"
#include "alidade/io/project/quantity.hpp"
#include "alidade/io/report/angle_format.hpp"

namespace alidade::io {
namespace {

// The kind of a single parameter, or ratio (plain numbers) when the name has
// no single component of a known kind.
Kind kind_of(std::string_view name) {
  const auto components = parameter_components(name);
  return components.size() == 1 ? components[0].kind : Kind::ratio;
}

}  // namespace

double parse_parameter_value(std::string_view name, std::string_view text,
                             const SourcePosition& position) {
  constexpr Units kSi{.length_m = 1.0, .image_m = 1.0, .angle_rad = 1.0, .time_s = 1.0};
  return parse_quantity(text, kind_of(name), kSi, position);
}

DisplayUnit display_unit(std::string_view name) {
  switch (kind_of(name)) {
    case Kind::angle:
      return {arcsec_from_rad(1.0), "\""};
    case Kind::angular_rate:
      return {arcsec_from_rad(1.0), "\"/s"};
    case Kind::length:
      return {1.0, " m"};
    case Kind::velocity:
      return {1.0, " m/s"};
    case Kind::time:
      return {1.0, " s"};
    case Kind::image:
      return name.ends_with(".c") || name.ends_with(".x0") || name.ends_with(".y0")
                 ? DisplayUnit{1e3, " mm"}
                 : DisplayUnit{1e6, " um"};
    default:
      break;
  }
  return {};
}

}  // namespace alidade::io
