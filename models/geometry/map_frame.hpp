// The rigorous map frame: UTM grid coordinates (E, N, h), h the ellipsoidal
// height, converted exactly (through GeographicLib) to and from a Cartesian
// local tangent frame, so that an observation model can work in Cartesian
// space while the user's coordinates stay in UTM.
//
// The local frame has its origin at a geodetic point O (e.g. the block
// centre on the ellipsoid) and the east, north, up axes of O:
//   p_local = T(O)^T (X(p) - X(O)),   X the ECEF position, T = ecef_from_enu.
// Going through geodetic coordinates, (E, N, h) -> (lat, lon, h) -> X ->
// p_local, the UTM point scale k (0.9996 on the central meridian) and the
// earth curvature are undone: distances and angles in the local frame are
// the physical ones.
//
// Jacobian: d(E, N, h)/d p_local = J_utm^geo^-1 J_gc^geo T(O), with
// J_gc^geo = d(lat, lon, h)/d X and J_utm^geo = d(lat, lon, h)/d(E, N, h)
// (frames.hpp).
//
// Grid axes at a point p: grid east, grid north and the ellipsoid normal
// (up). Grid north lies at the meridian convergence gamma (clockwise from
// true north), so the rotation from grid axes into local level ENU at p is
// the exact rotation Rz(-gamma) about the up axis, and into the local
// frame's axes
//   R_local_from_grid(p) = T(O)^T T(p) Rz(-gamma(p)).
// A photo attitude given relative to the grid at the photo, R_grid (camera
// into grid axes), is R_local_from_grid R_grid relative to the local frame.
#pragma once

#include "alidade/models/geometry/frames.hpp"

#include <Eigen/Core>

namespace alidade::models {

class MapFrame {
 public:
  MapFrame(const UtmZone& zone, const Geodetic& origin);

  const UtmZone& zone() const { return zone_; }
  const Geodetic& origin() const { return origin_; }

  Eigen::Vector3d local_from_utm(const Eigen::Vector3d& p_utm_m) const;
  Eigen::Vector3d utm_from_local(const Eigen::Vector3d& p_local_m) const;
  // d(E, N, h)/d p_local at p_local.
  Eigen::Matrix3d utm_wrt_local(const Eigen::Vector3d& p_local_m) const;
  // Rotation from the grid axes at p (E, N, h) into the local frame's axes.
  Eigen::Matrix3d local_from_grid_axes(const Eigen::Vector3d& p_utm_m) const;

 private:
  UtmZone zone_;
  Geodetic origin_;
  Eigen::Matrix3d ecef_from_local_;
};

// The origin of the local frame for a set of UTM points: their centroid's
// geodetic position, at height 0 on the ellipsoid.
Geodetic map_frame_origin(const UtmZone& zone, const Eigen::Vector3d& centroid_utm_m);

}  // namespace alidade::models
