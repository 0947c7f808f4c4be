// The rigorous map frame (see map_frame.hpp).
#include "alidade/models/geometry/map_frame.hpp"

#include "alidade/models/geometry/rotation.hpp"

#include <Eigen/LU>

namespace alidade::models {

MapFrame::MapFrame(const UtmZone& zone, const Geodetic& origin)
    : zone_(zone),
      origin_(origin),
      ecef_from_local_(ecef_from_enu(origin.lat_rad, origin.lon_rad)) {}

Eigen::Vector3d MapFrame::local_from_utm(const Eigen::Vector3d& p_utm_m) const {
  const UtmInverse g = geodetic_from_utm(zone_, p_utm_m(0), p_utm_m(1));
  return local_from_geodetic(origin_, {g.lat_rad, g.lon_rad, p_utm_m(2)});
}

Eigen::Vector3d MapFrame::utm_from_local(const Eigen::Vector3d& p_local_m) const {
  const Geodetic g = geodetic_from_local(origin_, p_local_m);
  const UtmProjection p = utm_from_geodetic(zone_, g.lat_rad, g.lon_rad);
  return {p.easting_m, p.northing_m, g.h_m};
}

Eigen::Matrix3d MapFrame::utm_wrt_local(const Eigen::Vector3d& p_local_m) const {
  const Geodetic g = geodetic_from_local(origin_, p_local_m);
  const UtmProjection p = utm_from_geodetic(zone_, g.lat_rad, g.lon_rad);
  const Eigen::Vector3d p_utm(p.easting_m, p.northing_m, g.h_m);
  return geodetic_wrt_utm(zone_, p_utm).inverse() * geodetic_wrt_ecef(g) * ecef_from_local_;
}

Eigen::Matrix3d MapFrame::local_from_grid_axes(const Eigen::Vector3d& p_utm_m) const {
  const UtmInverse g = geodetic_from_utm(zone_, p_utm_m(0), p_utm_m(1));
  return ecef_from_local_.transpose() * ecef_from_enu(g.lat_rad, g.lon_rad) *
         rotation_z(-g.convergence_rad);
}

Geodetic map_frame_origin(const UtmZone& zone, const Eigen::Vector3d& centroid_utm_m) {
  const UtmInverse g = geodetic_from_utm(zone, centroid_utm_m(0), centroid_utm_m(1));
  return {g.lat_rad, g.lon_rad, 0.0};
}

}  // namespace alidade::models
