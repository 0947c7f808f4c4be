// Direct georeferencing and check-point comparison (see direct_georeferencing.hpp).
#include "alidade/models/photogrammetry/direct_georeferencing.hpp"

#include "alidade/models/geometry/frames.hpp"
#include "alidade/models/photogrammetry/forward_intersection.hpp"
#include "alidade/models/photogrammetry/gps_imu_orientation.hpp"

#include <limits>

namespace alidade::models {

namespace {

using models::Block;
using models::PointKind;

std::vector<std::vector<int>> images_of_points(const Block& block) {
  std::vector<std::vector<int>> images(block.points.size());
  for (int i = 0; i < static_cast<int>(block.images.size()); ++i)
    images[block.images[i].point].push_back(i);
  return images;
}

// given - intersected of point q in the axes of the file comment.
PointDifference compare(const Block& block, int q, const Intersection& x) {
  const auto& point = block.points[q];
  PointDifference d{q, x.rays, std::nullopt, point.observed, x.failure};
  if (!x.point_m) return d;
  const bool geocentric = block.frame.kind == models::FrameKind::geocentric;
  if (geocentric && !(point.observed[0] && point.observed[1] && point.observed[2])) {
    d.failure = "geocentric point with an unobserved coordinate: not compared";
    return d;
  }
  Eigen::Vector3d difference_m = point.given - *x.point_m;
  if (geocentric) {
    const models::Geodetic g = models::geodetic_from_ecef(point.given);
    difference_m = models::ecef_from_enu(g.lat_rad, g.lon_rad).transpose() * difference_m;
  }
  for (int c = 0; c < 3; ++c)
    if (!point.observed[c]) difference_m(c) = std::numeric_limits<double>::quiet_NaN();
  d.difference_m = difference_m;
  return d;
}

}  // namespace

DirectGeoreferencing direct_georeferencing(const Block& block) {
  DirectGeoreferencing out;
  out.eo = eo_from_gps_imu(block);
  const BlockCollinearity collinearity(block);
  const auto images = images_of_points(block);
  out.point_m.resize(block.points.size());
  for (int q = 0; q < static_cast<int>(block.points.size()); ++q) {
    const Intersection x = intersect_point(collinearity, images[q], out.eo);
    out.point_m[q] = x.point_m;
    const auto kind = block.points[q].kind;
    if (kind == PointKind::control) out.control.push_back(compare(block, q, x));
    if (kind == PointKind::check) out.check.push_back(compare(block, q, x));
  }
  return out;
}

std::vector<PointDifference> intersect_check_points(const Block& block) {
  std::vector<std::optional<ExteriorOrientation>> eo;
  for (const auto& photo : block.photos) eo.push_back(photo.eo);
  const BlockCollinearity collinearity(block);
  const auto images = images_of_points(block);
  std::vector<PointDifference> out;
  for (int q = 0; q < static_cast<int>(block.points.size()); ++q)
    if (block.points[q].kind == PointKind::check)
      out.push_back(compare(block, q, intersect_point(collinearity, images[q], eo)));
  return out;
}

}  // namespace alidade::models
