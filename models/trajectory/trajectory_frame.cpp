// Frame coordinates and velocities of trajectory states (see trajectory_frame.hpp).
#include "alidade/models/trajectory/trajectory_frame.hpp"

#include "alidade/models/geometry/frames.hpp"

namespace alidade::models {

namespace {

Geodetic local_origin(const Frame& frame) {
  return {frame.origin_lat, frame.origin_lon, frame.origin_h};
}

UtmZone utm_zone(const Frame& frame) {
  return {frame.utm_zone, frame.northern};
}

}  // namespace

Eigen::Vector3d frame_from_ecef(const Frame& frame, const Eigen::Vector3d& p_ecef_m) {
  if (frame.kind == FrameKind::geocentric) return p_ecef_m;
  const Geodetic g = geodetic_from_ecef(p_ecef_m);
  if (frame.kind == FrameKind::local) return local_from_geodetic(local_origin(frame), g);
  const UtmProjection utm = utm_from_geodetic(utm_zone(frame), g.lat_rad, g.lon_rad);
  return {utm.easting_m, utm.northing_m, g.h_m};
}

Eigen::Vector3d ecef_from_frame(const Frame& frame, const Eigen::Vector3d& p_frame_m) {
  if (frame.kind == FrameKind::geocentric) return p_frame_m;
  if (frame.kind == FrameKind::local)
    return ecef_from_geodetic(geodetic_from_local(local_origin(frame), p_frame_m));
  const UtmInverse g = geodetic_from_utm(utm_zone(frame), p_frame_m.x(), p_frame_m.y());
  return ecef_from_geodetic({g.lat_rad, g.lon_rad, p_frame_m.z()});
}

Eigen::Vector3d frame_velocity(const Frame& frame, const Eigen::Vector3d& p_ecef_m,
                               const Eigen::Vector3d& v_ecef_m_s) {
  if (frame.kind == FrameKind::geocentric) return v_ecef_m_s;
  const Eigen::Vector3d step = kVelocityStepS * v_ecef_m_s;
  return (frame_from_ecef(frame, p_ecef_m + step) - frame_from_ecef(frame, p_ecef_m - step)) /
         (2 * kVelocityStepS);
}

Eigen::Vector3d ecef_velocity(const Frame& frame, const Eigen::Vector3d& p_frame_m,
                              const Eigen::Vector3d& v_frame_m_s) {
  if (frame.kind == FrameKind::geocentric) return v_frame_m_s;
  const Eigen::Vector3d step = kVelocityStepS * v_frame_m_s;
  return (ecef_from_frame(frame, p_frame_m + step) - ecef_from_frame(frame, p_frame_m - step)) /
         (2 * kVelocityStepS);
}

}  // namespace alidade::models
