// Command-line units of a named parameter; see parameter_units.hpp.
#include "alidade/io/report/parameter_units.hpp"

#include "alidade/io/project/parameter_components.hpp"
#include "alidade/io/project/quantity.hpp"
#include "alidade/models/parameters/parameter_catalogue.hpp"

namespace alidade::io {

double parse_parameter_value(std::string_view name, std::string_view text,
                             const SourcePosition& position) {
  constexpr Units kSi{.length_m = 1.0, .image_m = 1.0, .angle_rad = 1.0, .time_s = 1.0};
  const auto quantity = models::quantity_of_parameter(name);
  return parse_quantity(text, quantity ? input_kind(*quantity) : Kind::ratio, kSi, position);
}

DisplayUnit display_unit(std::string_view name) {
  const auto quantity = models::quantity_of_parameter(name);
  if (!quantity) return {};
  switch (*quantity) {
    case models::Quantity::scale:
    case models::Quantity::per_image_1:
    case models::Quantity::per_image_2:
    case models::Quantity::per_image_4:
    case models::Quantity::per_image_6:
      return {};  // plain numbers on the command line
    default:
      return display_unit(*quantity);
  }
}

}  // namespace alidade::io
