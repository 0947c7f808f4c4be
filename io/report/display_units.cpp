// The display units (see display_units.hpp).
#include "alidade/io/report/display_units.hpp"

#include <numbers>

namespace alidade::io {

double arcsec_from_rad(double angle_rad) {
  return angle_rad * (180.0 / std::numbers::pi) * 3600.0;
}

DisplayUnit display_unit(models::Quantity quantity) {
  using Q = models::Quantity;
  switch (quantity) {
    case Q::length:
      return {1.0, " m", "m"};
    case Q::velocity:
      return {1.0, " m/s", "m/s"};
    case Q::angle:
      return {arcsec_from_rad(1.0), "\"", "arcsec"};
    case Q::angular_rate:
      return {arcsec_from_rad(1.0), "\"/s", "arcsec/s"};
    case Q::time:
      return {1.0, " s", "s"};
    case Q::scale:
      return {1e6, " ppm", "ppm"};
    case Q::image_length:
      return {1e3, " mm", "mm"};
    case Q::image_correction:
      return {1e6, " um", "um"};
    case Q::per_image_1:
      return {1e-3, " mm^-1", "mm^-1"};
    case Q::per_image_2:
      return {1e-6, " mm^-2", "mm^-2"};
    case Q::per_image_4:
      return {1e-12, " mm^-4", "mm^-4"};
    case Q::per_image_6:
      return {1e-18, " mm^-6", "mm^-6"};
  }
  return {};
}

double to_display(models::Quantity quantity, double si) {
  // Angles as arcsec_from_rad forms them (radians to degrees, then to
  // arc-seconds), so that every angle shown rounds alike.
  if (quantity == models::Quantity::angle || quantity == models::Quantity::angular_rate)
    return arcsec_from_rad(si);
  return si * display_unit(quantity).per_si;
}

}  // namespace alidade::io
