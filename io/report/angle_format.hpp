// Angles for reports, in the style of the ICC paper's Table 2:
//   format_dms(0.0012878 rad, 2)  ->  0° 4' 25.63"
//   format_dms(-5.4468e-4 rad, 2) -> -0° 1' 52.35"
// The angle is rounded once, in units of 10^-decimals arc-seconds, before it
// is split into degrees, minutes and seconds, so 179° 59' 59.9996" prints as
// 180° 0' 0.00" (never 60.00"). The sign stands in front of the degrees and
// applies to the whole angle; an angle that rounds to zero has no sign.
#pragma once

#include "alidade/io/report/display_units.hpp"

#include <string>

namespace alidade::io {

// D° M' S.ss" of `angle_rad`, seconds with `second_decimals` decimals (0..9).
std::string format_dms(double angle_rad, int second_decimals = 2);

// `angle_rad` in arc-seconds with `decimals` decimals and the " sign: 2.12".
std::string format_arcsec(double angle_rad, int decimals = 2);

}  // namespace alidade::io
