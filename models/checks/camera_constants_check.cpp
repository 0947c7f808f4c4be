// Camera constants (see plausibility.hpp): the principal distance of any
// real frame camera lies between 1 mm (a phone) and 2 m (a long-focus
// reconnaissance lens), and its principal point lies within half the
// principal distance of the format's centre. A value outside is a unit
// mistake: c=120000 meant in um read as mm is 120 m; c=0.12 meant in m read
// as mm is 0.12 mm.
#include "alidade/models/checks/plausibility.hpp"

#include <cmath>
#include <string>

namespace alidade::models {
namespace {

constexpr double kSmallestPrincipalDistance_m = 1e-3;
constexpr double kLargestPrincipalDistance_m = 2.0;

std::string millimetres(double value_m) {
  char text[64];
  std::snprintf(text, sizeof text, "%.6g mm", value_m * 1e3);
  return text;
}

void check_principal_distance(const Camera& camera) {
  const double c = camera.c;
  if (c >= kSmallestPrincipalDistance_m && c <= kLargestPrincipalDistance_m) return;
  const std::string cause =
      c > kLargestPrincipalDistance_m
          ? "c given in um or pixels where the image unit is mm (units image=)?"
          : "c given in m or cm where the image unit is mm (units image=)?";
  throw InputError(camera.where,
                   "camera " + camera.id + ": principal distance c = " + millimetres(c) +
                       " is outside the range of any camera (1 mm .. 2000 mm): " + cause);
}

void check_principal_point(const Camera& camera) {
  const double offset = std::hypot(camera.x0, camera.y0);
  if (offset <= 0.5 * camera.c) return;
  throw InputError(
      camera.where,
      "camera " + camera.id + ": principal point x0, y0 = " + millimetres(camera.x0) + ", " +
          millimetres(camera.y0) + " lies more than c/2 from the centre of the format (c = " +
          millimetres(camera.c) + "): x0, y0 measured from a corner, or in another unit?");
}

}  // namespace

void check_camera_constants(const Block& block) {
  for (const Camera& camera : block.cameras) {
    check_principal_distance(camera);
    check_principal_point(camera);
  }
}

}  // namespace alidade::models
