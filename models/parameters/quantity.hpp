// The kind of quantity of a parameter component or a residual: what it is
// measured in inside the program (SI: m, rad, s, m/s, rad/s; image
// quantities in metres of the image plane). Each kind has one display unit,
// applied only where io formats a value (io/report/display_units.hpp):
//   length              m          velocity           m/s
//   angle               arcsec     angular_rate       arcsec/s
//   time                s          scale              ppm (a ratio)
//   image_length        mm (c, x0, y0)
//   image_correction    um (Ebner b1..b12, image residuals)
//   per_image_1/2/4/6   mm^-1, mm^-2, mm^-4, mm^-6 (Brown p1 p2, k1, k2, k3)
#pragma once

namespace alidade::models {

enum class Quantity {
  length,
  velocity,
  angle,
  angular_rate,
  time,
  scale,
  image_length,
  image_correction,
  per_image_1,
  per_image_2,
  per_image_4,
  per_image_6,
};

}  // namespace alidade::models
