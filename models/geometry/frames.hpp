// Geodetic frames on WGS84, all conversions through GeographicLib
// (Geocentric, LocalCartesian, UTMUPS). Radians and metres throughout.
//
// Geodetic vectors and Jacobians are ordered (lat, lon, h); UTM vectors
// (E, N, h) with h the ellipsoidal height.
//
// Local level: T(lambda, phi) = ecef_from_enu(lat, lon) has the columns
//   e = (-sin lon, cos lon, 0), n = (-sin lat cos lon, -sin lat sin lon, cos lat),
//   u = (cos lat cos lon, cos lat sin lon, sin lat).
// J_geo^gc = d(X, Y, Z)/d(lat, lon, h) = [(M + h) n, (N + h) cos lat e, u]
// with M, N the meridian and prime-vertical radii of curvature, so its
// inverse d(lat, lon, h)/d(X, Y, Z) has the rows n^T/(M + h),
// e^T/((N + h) cos lat), u^T.
//
// UTM: the projection is conformal, so at a point with meridian convergence
// gamma (bearing of grid north clockwise from true north) and point scale k
//   (dE, dN) = k Rz(gamma) (de, dn)     (de, dn: east, north on the ellipsoid)
// where Rz is the 2x2 counter-clockwise rotation. Hence
// J_utm^geo = d(lat, lon, h)/d(E, N, h) has the rows
//   (1/(k M)) (-sin gamma, cos gamma, 0), (1/(k N cos lat)) (cos gamma, sin gamma, 0), (0, 0, 1).
//
// Scale factor of the UTM lever-arm term (ICC paper, section 2.3, R(mu^j)):
//   mu = k R / (R + h),   R = sqrt(M N) (Gaussian mean radius at the latitude).
// A metric offset d, expressed in grid-aligned axes at ellipsoidal height h,
// changes the grid coordinates by k R/(R + h) d horizontally (reduction from
// height h to the ellipsoid, then the projection's point scale) and by d
// vertically; so the antenna's UTM position is P + R(mu) R(omega,phi,kappa) a.
// The same mu makes the IMU chain T^T J_geo^gc J_utm^geo R(mu) a rotation:
// the product equals diag(s_e, s_n, 1) Rz3(-gamma) with s_e = (N + h)/N mu/k
// and s_n = (M + h)/M mu/k, both 1 up to |h (M - N)| / (2 M N), about 1e-6 for
// h = 3000 m; the inverse choice mu = k (R + h)/R would leave factors
// ((R + h)/R)^2, 1e-3 off at that height.
#pragma once

#include "alidade/models/block.hpp"

#include <Eigen/Core>

#include <array>

namespace alidade::models {

struct Geodetic {
  double lat_rad = 0;
  double lon_rad = 0;
  double h_m = 0;
};

Eigen::Vector3d ecef_from_geodetic(const Geodetic& g);
Geodetic geodetic_from_ecef(const Eigen::Vector3d& p_ecef_m);

double meridian_radius_m(double lat_rad);        // M
double prime_vertical_radius_m(double lat_rad);  // N

// T(lambda, phi): rotates local-level ENU vectors into ECEF.
Eigen::Matrix3d ecef_from_enu(double lat_rad, double lon_rad);
// T ned_from_enu()^T: rotates local-level NED vectors into ECEF.
Eigen::Matrix3d ecef_from_ned(double lat_rad, double lon_rad);
// dT/dlat and dT/dlon.
struct EcefFromEnuDerivatives {
  Eigen::Matrix3d d_lat;
  Eigen::Matrix3d d_lon;
};
EcefFromEnuDerivatives ecef_from_enu_derivatives(double lat_rad, double lon_rad);

// J_geo^gc = d(X, Y, Z)/d(lat, lon, h) and its inverse.
Eigen::Matrix3d ecef_wrt_geodetic(const Geodetic& g);
Eigen::Matrix3d geodetic_wrt_ecef(const Geodetic& g);

// T at the geodetic position of an ECEF point and its derivatives wrt the
// point's coordinates: d_ecef[i] = dT/dX_i (X_0 = X, X_1 = Y, X_2 = Z).
struct LocalLevel {
  Eigen::Matrix3d ecef_from_enu;
  std::array<Eigen::Matrix3d, 3> d_ecef;
};
LocalLevel local_level_at(const Eigen::Vector3d& p_ecef_m);

// Local tangent-plane (ENU) coordinates about an origin (frame local).
Eigen::Vector3d local_from_geodetic(const Geodetic& origin, const Geodetic& g);
Geodetic geodetic_from_local(const Geodetic& origin, const Eigen::Vector3d& p_enu_m);

// UTM on WGS84 in a given zone (extended beyond its standard limits as UTMUPS allows).
struct UtmZone {
  int zone = 31;
  bool northern = true;
};
struct UtmProjection {
  double easting_m = 0;
  double northing_m = 0;
  double convergence_rad = 0;  // gamma
  double scale = 1;            // k
};
struct UtmInverse {
  double lat_rad = 0;
  double lon_rad = 0;
  double convergence_rad = 0;
  double scale = 1;
};
UtmProjection utm_from_geodetic(const UtmZone& zone, double lat_rad, double lon_rad);
UtmInverse geodetic_from_utm(const UtmZone& zone, double easting_m, double northing_m);

// J_utm^geo = d(lat, lon, h)/d(E, N, h) at p = (E, N, h).
Eigen::Matrix3d geodetic_wrt_utm(const UtmZone& zone, const Eigen::Vector3d& p_utm_m);
// mu = k R/(R + h) at p = (E, N, h) (see the file comment).
double utm_lever_arm_scale(const UtmZone& zone, const Eigen::Vector3d& p_utm_m);

// The rotation from the axes in which a photo attitude R(omega, phi, kappa)
// is expressed (docs/project-format.md, "Conventions") into local-level ENU at the frame point p:
//   geocentric: identity (the attitude is already relative to local level);
//   utm:        T^T J_geo^gc J_utm^geo R(mu) at p (ICC paper, section 2.3; a rotation
//               by -gamma up to the ~1e-6 anisotropy noted above);
//   local:      T(p)^T T(origin).
Eigen::Matrix3d enu_from_attitude_axes(const Frame& frame, const Eigen::Vector3d& p_frame_m);

}  // namespace alidade::models
