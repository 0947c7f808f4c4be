// The display units: how a value of each kind of quantity
// (models/parameters/quantity.hpp, SI inside the program) is shown in
// report.txt, the plots and on the command line. The one place where SI
// values are converted for display:
//   length m, velocity m/s, angle arcsec ("), angular rate arcsec/s,
//   time s, scale ppm, image length mm, image correction um,
//   Brown coefficients mm^-1, mm^-2, mm^-4, mm^-6.
// Degrees, minutes and seconds of an angle are io/report/angle_format.hpp;
// units read from the project format are io/project/quantity.hpp.
#pragma once

#include "alidade/models/parameters/quantity.hpp"

#include <string_view>

namespace alidade::io {

struct DisplayUnit {
  double per_si = 1;           // shown value = SI value * per_si
  std::string_view unit = "";  // appended to the number, e.g. "\"", " mm"
  std::string_view name = "";  // the unit alone, e.g. "arcsec", "mm" (column heads, labels)
};

DisplayUnit display_unit(models::Quantity quantity);

// `si` in the display unit of `quantity`.
double to_display(models::Quantity quantity, double si);

// Radians to arc-seconds.
double arcsec_from_rad(double angle_rad);

}  // namespace alidade::io
