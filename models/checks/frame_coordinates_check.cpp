// Coordinates against the project's frame (see plausibility.hpp). Every
// given point coordinate, tie-point approximation, GPS antenna position and
// photo approximation must lie where its frame can hold a point of an
// aerial or terrestrial block:
//   geocentric: 6.2e6 m <= |X Y Z| <= 6.5e6 m (the Earth's radius is
//               6.357e6 .. 6.378e6 m; heights -160 km .. +120 km);
//   utm:        0 <= E <= 1000 km, -10000 km <= N <= 10000 km, -1 km <= h <= 20 km
//               (eastings lie within 170 .. 830 km in the zone, northings
//               within 0 .. 10000 km with the southern false northing);
//   local:      a geodetic height of -10 .. 100 km (from E N U and the origin).
// Outside, the coordinates belong to another frame (UTM values in a
// geocentric project, ECEF values in a UTM one) or another unit; the message
// names the record and the likely frame.
#include "alidade/models/checks/plausibility.hpp"
#include "alidade/models/geometry/frames.hpp"

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

namespace alidade::models {
namespace {

bool fits_geocentric(const Eigen::Vector3d& p) {
  return p.norm() >= 6.2e6 && p.norm() <= 6.5e6;
}

bool fits_utm(const Eigen::Vector3d& p) {
  return p.x() >= 0 && p.x() <= 1e6 && std::abs(p.y()) <= 1e7 && p.z() >= -1e3 && p.z() <= 2e4;
}

// The local tangent plane holds any point, but one on or above the Earth
// lies at a geodetic height of -10 .. 100 km (U alone would reject blocks far
// from the origin, whose U follows the Earth's curvature).
bool fits_local(const Frame& frame, const Eigen::Vector3d& p) {
  const Geodetic origin{frame.origin_lat, frame.origin_lon, frame.origin_h};
  const double h_m = geodetic_from_local(origin, p).h_m;
  return h_m >= -1e4 && h_m <= 1e5;
}

bool fits(const Frame& frame, const Eigen::Vector3d& p) {
  switch (frame.kind) {
    case FrameKind::geocentric:
      return fits_geocentric(p);
    case FrameKind::utm:
      return fits_utm(p);
    case FrameKind::local:
      break;
  }
  return fits_local(frame, p);
}

// The frame the coordinates look like, for the message.
std::string likely_frame(const Eigen::Vector3d& p) {
  if (fits_geocentric(p)) return "they look geocentric (ECEF X Y Z)";
  if (fits_utm(p)) return "they look like UTM E N h";
  return "they fit no frame: a unit (km, ft) or a swapped field?";
}

const char* range(const Frame& frame) {
  switch (frame.kind) {
    case FrameKind::geocentric:
      return "frame geocentric: 6200 km <= |X Y Z| <= 6500 km";
    case FrameKind::utm:
      return "frame utm: 0 <= E <= 1000 km, |N| <= 10000 km, -1 km <= h <= 20 km";
    case FrameKind::local:
      break;
  }
  return "frame local: a geodetic height of -10 .. 100 km";
}

// A coordinate triple with its unobserved components set to the middle of
// the frame's range, so that only what is given is checked; none in the
// geocentric and local frames, whose ranges need all three.
std::optional<Eigen::Vector3d> given_part(const Frame& frame, const Eigen::Vector3d& p,
                                          const std::array<bool, 3>& observed) {
  const bool all = observed[0] && observed[1] && observed[2];
  if (frame.kind != FrameKind::utm && !all) return std::nullopt;
  const Eigen::Vector3d middle(5e5, 0, 0);  // utm
  Eigen::Vector3d q = p;
  for (int k = 0; k < 3; ++k)
    if (!observed[static_cast<std::size_t>(k)]) q[k] = middle[k];
  return q;
}

void require_fit(const Frame& frame, const std::optional<Eigen::Vector3d>& given,
                 const std::string& what, const SourceLocation& where) {
  if (!given || fits(frame, *given)) return;
  const Eigen::Vector3d& p = *given;
  char values[160];
  std::snprintf(values, sizeof values, "%.3f %.3f %.3f m", p.x(), p.y(), p.z());
  throw InputError(where, what + " " + values + " is outside " + range(frame) + "; " +
                              likely_frame(p) + " (frame record or coordinate file wrong?)");
}

}  // namespace

void check_frame_coordinates(const Block& block) {
  const Frame& frame = block.frame;
  for (const Point& point : block.points) {
    if (point.kind != PointKind::tie)
      require_fit(frame, given_part(frame, point.given, point.observed),
                  "point " + point.id + ": given coordinates", point.where);
    else if (point.approx)
      require_fit(frame, *point.approx, "point " + point.id + ": approximation", point.where);
  }
  for (const GpsObservation& gps : block.gps)
    require_fit(
        frame, given_part(frame, gps.position_m, gps.observed),
        "gps " + block.photos[static_cast<std::size_t>(gps.photo)].id + ": antenna position",
        gps.where);
  for (const Photo& photo : block.photos)
    if (photo.eo)
      require_fit(frame, Eigen::Vector3d((*photo.eo)[0], (*photo.eo)[1], (*photo.eo)[2]),
                  "photo " + photo.id + ": eo position", photo.where);
}

}  // namespace alidade::models
