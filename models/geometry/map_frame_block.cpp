// A UTM block in the Cartesian map frame and back (see map_frame_block.hpp).
#include "alidade/models/geometry/map_frame_block.hpp"

#include "alidade/models/geometry/rotation.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <optional>
#include <string>

namespace alidade::models {

namespace {

bool all_observed(const std::array<bool, 3>& observed) {
  return std::all_of(observed.begin(), observed.end(), [](bool b) { return b; });
}

[[noreturn]] void fail_partial(const SourceLocation& where, const std::string& what) {
  throw InputError(where, "frame utm (rigorous) needs E, N and h of every " + what +
                              "; give all three, or use frame utm ZONE model=plane");
}

// Diagonal sigmas in E N h axes -> local axes (see the header): negative
// (group default) and zero (fixed) sigmas are kept.
Eigen::Vector3d local_sigma(const Eigen::Matrix3d& local_wrt_utm, const Eigen::Vector3d& sigma) {
  if ((sigma.array() <= 0).any()) return sigma;
  const Eigen::Matrix3d c =
      local_wrt_utm * sigma.cwiseAbs2().asDiagonal() * local_wrt_utm.transpose();
  return c.diagonal().cwiseSqrt();
}

Eigen::Matrix3d local_wrt_utm_at(const MapFrame& map, const Eigen::Vector3d& p_utm_m) {
  return map.utm_wrt_local(map.local_from_utm(p_utm_m)).inverse();
}

// A full a priori covariance (cov=) in E N h axes -> local axes: J C J^T,
// exactly, correlations included.
void convert_covariance(const Eigen::Matrix3d& local_wrt_utm,
                        std::optional<Eigen::Matrix3d>& covariance_m2) {
  if (covariance_m2) covariance_m2 = local_wrt_utm * *covariance_m2 * local_wrt_utm.transpose();
}

void convert_photos(const MapFrame& map, Block& block) {
  for (Photo& photo : block.photos) {
    if (!photo.eo) continue;
    auto& eo = *photo.eo;
    const Eigen::Vector3d p_utm(eo[0], eo[1], eo[2]);
    const Eigen::Vector3d p = map.local_from_utm(p_utm);
    const Eigen::Vector3d opk = local_attitude_from_grid(map, p_utm, {eo[3], eo[4], eo[5]});
    eo = {p(0), p(1), p(2), opk(0), opk(1), opk(2)};
    if (photo.velocity_m_s) photo.velocity_m_s = local_wrt_utm_at(map, p_utm) * *photo.velocity_m_s;
  }
}

void convert_points(const MapFrame& map, Block& block) {
  for (Point& point : block.points) {
    if (point.approx) point.approx = map.local_from_utm(*point.approx);
    if (point.kind == PointKind::tie) continue;
    if (!all_observed(point.observed)) fail_partial(point.where, "control and check point");
    const Eigen::Matrix3d local_wrt_utm = local_wrt_utm_at(map, point.given);
    point.sigma_m = local_sigma(local_wrt_utm, point.sigma_m);
    convert_covariance(local_wrt_utm, point.covariance_m2);
    point.given = map.local_from_utm(point.given);
  }
}

void convert_gps(const MapFrame& map, Block& block) {
  for (GpsObservation& gps : block.gps) {
    if (!all_observed(gps.observed)) fail_partial(gps.where, "GPS observation");
    const Eigen::Matrix3d local_wrt_utm = local_wrt_utm_at(map, gps.position_m);
    gps.sigma_m = local_sigma(local_wrt_utm, gps.sigma_m);
    convert_covariance(local_wrt_utm, gps.covariance_m2);
    gps.position_m = map.local_from_utm(gps.position_m);
  }
}

}  // namespace

MapFrame block_map_frame(const Block& utm_block) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int count = 0;
  const auto add = [&](const Eigen::Vector3d& p) { sum += p, ++count; };
  for (const GpsObservation& gps : utm_block.gps) add(gps.position_m);
  for (const Photo& photo : utm_block.photos)
    if (photo.eo) add({(*photo.eo)[0], (*photo.eo)[1], (*photo.eo)[2]});
  for (const Point& point : utm_block.points) {
    if (point.kind != PointKind::tie)
      add(point.given);
    else if (point.approx)
      add(*point.approx);
  }
  const UtmZone zone{utm_block.frame.utm_zone, utm_block.frame.northern};
  // Without any coordinate the block cannot be adjusted; the zone's central
  // meridian at the equator keeps the conversion defined until that is reported.
  const Eigen::Vector3d centroid =
      count > 0 ? Eigen::Vector3d(sum / count) : Eigen::Vector3d(500000.0, 0.0, 0.0);
  return MapFrame(zone, map_frame_origin(zone, centroid));
}

Block cartesian_block(const Block& utm_block, const MapFrame& map) {
  Block block = utm_block;
  block.frame = Frame{};
  block.frame.kind = FrameKind::local;
  block.frame.origin_lat = map.origin().lat_rad;
  block.frame.origin_lon = map.origin().lon_rad;
  block.frame.origin_h = map.origin().h_m;
  convert_photos(map, block);
  convert_points(map, block);
  convert_gps(map, block);
  return block;
}

void utm_estimates(const Block& cartesian, const MapFrame& map, Block& utm_block) {
  utm_block.cameras = cartesian.cameras;
  utm_block.mounts = cartesian.mounts;
  for (size_t i = 0; i < utm_block.photos.size(); ++i) {
    const auto& local = cartesian.photos[i].eo;
    if (!local) continue;
    const Eigen::Vector3d p = map.utm_from_local({(*local)[0], (*local)[1], (*local)[2]});
    const Eigen::Vector3d opk =
        grid_attitude_from_local(map, p, {(*local)[3], (*local)[4], (*local)[5]});
    utm_block.photos[i].eo = std::array<double, 6>{p(0), p(1), p(2), opk(0), opk(1), opk(2)};
  }
  for (size_t i = 0; i < utm_block.points.size(); ++i)
    if (cartesian.points[i].approx)
      utm_block.points[i].approx = map.utm_from_local(*cartesian.points[i].approx);
}

Eigen::Vector3d grid_attitude_from_local(const MapFrame& map, const Eigen::Vector3d& p_utm_m,
                                         const Eigen::Vector3d& opk_local_rad) {
  return opk_from_rotation(map.local_from_grid_axes(p_utm_m).transpose() *
                           rotation_opk(opk_local_rad));
}

Eigen::Vector3d local_attitude_from_grid(const MapFrame& map, const Eigen::Vector3d& p_utm_m,
                                         const Eigen::Vector3d& opk_grid_rad) {
  return opk_from_rotation(map.local_from_grid_axes(p_utm_m) * rotation_opk(opk_grid_rad));
}

}  // namespace alidade::models
