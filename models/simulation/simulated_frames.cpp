// The simulator's truth in the block's frame (see simulated_frames.hpp).
#include "alidade/models/simulation/simulated_frames.hpp"

#include <Eigen/SVD>

namespace alidade::models::simulation {

Eigen::Vector3d frame_from_geodetic(const Frame& frame, const Geodetic& g) {
  switch (frame.kind) {
    case FrameKind::geocentric:
      return ecef_from_geodetic(g);
    case FrameKind::utm: {
      const UtmProjection p =
          utm_from_geodetic({frame.utm_zone, frame.northern}, g.lat_rad, g.lon_rad);
      return {p.easting_m, p.northing_m, g.h_m};
    }
    case FrameKind::local:
      return local_from_geodetic({frame.origin_lat, frame.origin_lon, frame.origin_h}, g);
  }
  return Eigen::Vector3d::Zero();
}

// J = d(frame coordinates) / d(local-level ENU at g), by central differences
// of +-10 m through GeographicLib: truncation ~ (10 m / 6.4e6 m)^2 = 2e-12,
// rounding ~ 1e-9 m / 20 m = 5e-11 (relative).
Eigen::Matrix3d frame_wrt_enu(const Frame& frame, const Geodetic& g) {
  const Eigen::Matrix3d t = ecef_from_enu(g.lat_rad, g.lon_rad);
  if (frame.kind == FrameKind::geocentric) return t;
  constexpr double kStep_m = 10;
  const Eigen::Vector3d x = ecef_from_geodetic(g);
  Eigen::Matrix3d j;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d plus =
        frame_from_geodetic(frame, geodetic_from_ecef(x + kStep_m * t.col(i)));
    const Eigen::Vector3d minus =
        frame_from_geodetic(frame, geodetic_from_ecef(x - kStep_m * t.col(i)));
    j.col(i) = (plus - minus) / (2 * kStep_m);
  }
  return j;
}

Eigen::Matrix3d attitude_axes_from_enu(const Frame& frame, const Eigen::Matrix3d& j) {
  if (frame.kind == FrameKind::geocentric) return Eigen::Matrix3d::Identity();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(j, Eigen::ComputeFullU | Eigen::ComputeFullV);
  return svd.matrixU() * svd.matrixV().transpose();
}

}  // namespace alidade::models::simulation
