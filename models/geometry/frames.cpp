// WGS84 frames through GeographicLib (see frames.hpp).
#include "alidade/models/geometry/frames.hpp"

#include "alidade/models/geometry/rotation.hpp"

#include <GeographicLib/Ellipsoid.hpp>
#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/LocalCartesian.hpp>
#include <GeographicLib/UTMUPS.hpp>

#include <cmath>
#include <numbers>
#include <vector>

namespace alidade::models {

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

}  // namespace

Eigen::Vector3d ecef_from_geodetic(const Geodetic& g) {
  Eigen::Vector3d p;
  GeographicLib::Geocentric::WGS84().Forward(g.lat_rad * kDegPerRad, g.lon_rad * kDegPerRad, g.h_m,
                                             p(0), p(1), p(2));
  return p;
}

Geodetic geodetic_from_ecef(const Eigen::Vector3d& p_ecef_m) {
  double lat_deg = 0, lon_deg = 0, h_m = 0;
  GeographicLib::Geocentric::WGS84().Reverse(p_ecef_m(0), p_ecef_m(1), p_ecef_m(2), lat_deg,
                                             lon_deg, h_m);
  return {lat_deg / kDegPerRad, lon_deg / kDegPerRad, h_m};
}

double meridian_radius_m(double lat_rad) {
  return GeographicLib::Ellipsoid::WGS84().MeridionalCurvatureRadius(lat_rad * kDegPerRad);
}

double prime_vertical_radius_m(double lat_rad) {
  return GeographicLib::Ellipsoid::WGS84().TransverseCurvatureRadius(lat_rad * kDegPerRad);
}

Eigen::Matrix3d ecef_from_enu(double lat_rad, double lon_rad) {
  std::vector<double> m(9);
  double x = 0, y = 0, z = 0;
  GeographicLib::Geocentric::WGS84().Forward(lat_rad * kDegPerRad, lon_rad * kDegPerRad, 0, x, y, z,
                                             m);
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(m.data());
}

Eigen::Matrix3d ecef_from_ned(double lat_rad, double lon_rad) {
  return ecef_from_enu(lat_rad, lon_rad) * ned_from_enu().transpose();
}

EcefFromEnuDerivatives ecef_from_enu_derivatives(double lat_rad, double lon_rad) {
  const double sl = std::sin(lat_rad), cl = std::cos(lat_rad);
  const double so = std::sin(lon_rad), co = std::cos(lon_rad);
  EcefFromEnuDerivatives d;
  // Columns d e, d n, d u.
  d.d_lat << 0, -cl * co, -sl * co,  //
      0, -cl * so, -sl * so,         //
      0, -sl, cl;
  d.d_lon << -co, sl * so, -cl * so,  //
      -so, -sl * co, cl * co,         //
      0, 0, 0;
  return d;
}

Eigen::Matrix3d ecef_wrt_geodetic(const Geodetic& g) {
  const Eigen::Matrix3d t = ecef_from_enu(g.lat_rad, g.lon_rad);
  Eigen::Matrix3d j;
  j.col(0) = (meridian_radius_m(g.lat_rad) + g.h_m) * t.col(1);
  j.col(1) = (prime_vertical_radius_m(g.lat_rad) + g.h_m) * std::cos(g.lat_rad) * t.col(0);
  j.col(2) = t.col(2);
  return j;
}

namespace {

// d(lat, lon, h)/d(X, Y, Z) given T = ecef_from_enu at g: rows n^T/(M + h),
// e^T/((N + h) cos lat), u^T.
Eigen::Matrix3d geodetic_wrt_ecef(const Geodetic& g, const Eigen::Matrix3d& t) {
  Eigen::Matrix3d j;
  j.row(0) = t.col(1).transpose() / (meridian_radius_m(g.lat_rad) + g.h_m);
  j.row(1) =
      t.col(0).transpose() / ((prime_vertical_radius_m(g.lat_rad) + g.h_m) * std::cos(g.lat_rad));
  j.row(2) = t.col(2).transpose();
  return j;
}

}  // namespace

Eigen::Matrix3d geodetic_wrt_ecef(const Geodetic& g) {
  return geodetic_wrt_ecef(g, ecef_from_enu(g.lat_rad, g.lon_rad));
}

LocalLevel local_level_at(const Eigen::Vector3d& p_ecef_m) {
  const Geodetic g = geodetic_from_ecef(p_ecef_m);
  LocalLevel level;
  level.ecef_from_enu = ecef_from_enu(g.lat_rad, g.lon_rad);
  const Eigen::Matrix3d d_geo = geodetic_wrt_ecef(g, level.ecef_from_enu);
  const EcefFromEnuDerivatives d_t = ecef_from_enu_derivatives(g.lat_rad, g.lon_rad);
  for (int i = 0; i < 3; ++i) level.d_ecef[i] = d_t.d_lat * d_geo(0, i) + d_t.d_lon * d_geo(1, i);
  return level;
}

Eigen::Vector3d local_from_geodetic(const Geodetic& origin, const Geodetic& g) {
  const GeographicLib::LocalCartesian local(origin.lat_rad * kDegPerRad,
                                            origin.lon_rad * kDegPerRad, origin.h_m);
  Eigen::Vector3d p;
  local.Forward(g.lat_rad * kDegPerRad, g.lon_rad * kDegPerRad, g.h_m, p(0), p(1), p(2));
  return p;
}

Geodetic geodetic_from_local(const Geodetic& origin, const Eigen::Vector3d& p_enu_m) {
  const GeographicLib::LocalCartesian local(origin.lat_rad * kDegPerRad,
                                            origin.lon_rad * kDegPerRad, origin.h_m);
  double lat_deg = 0, lon_deg = 0, h_m = 0;
  local.Reverse(p_enu_m(0), p_enu_m(1), p_enu_m(2), lat_deg, lon_deg, h_m);
  return {lat_deg / kDegPerRad, lon_deg / kDegPerRad, h_m};
}

UtmProjection utm_from_geodetic(const UtmZone& zone, double lat_rad, double lon_rad) {
  int zone_out = 0;
  bool northern_out = true;
  UtmProjection p;
  double gamma_deg = 0;
  GeographicLib::UTMUPS::Forward(lat_rad * kDegPerRad, lon_rad * kDegPerRad, zone_out, northern_out,
                                 p.easting_m, p.northing_m, gamma_deg, p.scale, zone.zone);
  if (northern_out != zone.northern) {
    // Continue the northing across the equator into the requested hemisphere.
    GeographicLib::UTMUPS::Transfer(zone_out, northern_out, p.easting_m, p.northing_m, zone.zone,
                                    zone.northern, p.easting_m, p.northing_m, zone_out);
  }
  p.convergence_rad = gamma_deg / kDegPerRad;
  return p;
}

UtmInverse geodetic_from_utm(const UtmZone& zone, double easting_m, double northing_m) {
  double lat_deg = 0, lon_deg = 0, gamma_deg = 0;
  UtmInverse g;
  GeographicLib::UTMUPS::Reverse(zone.zone, zone.northern, easting_m, northing_m, lat_deg, lon_deg,
                                 gamma_deg, g.scale);
  g.lat_rad = lat_deg / kDegPerRad;
  g.lon_rad = lon_deg / kDegPerRad;
  g.convergence_rad = gamma_deg / kDegPerRad;
  return g;
}

Eigen::Matrix3d geodetic_wrt_utm(const UtmZone& zone, const Eigen::Vector3d& p_utm_m) {
  const UtmInverse g = geodetic_from_utm(zone, p_utm_m(0), p_utm_m(1));
  const double sg = std::sin(g.convergence_rad), cg = std::cos(g.convergence_rad);
  const double lat_scale = 1.0 / (g.scale * meridian_radius_m(g.lat_rad));
  const double lon_scale =
      1.0 / (g.scale * prime_vertical_radius_m(g.lat_rad) * std::cos(g.lat_rad));
  Eigen::Matrix3d j;
  j << -sg * lat_scale, cg * lat_scale, 0,  //
      cg * lon_scale, sg * lon_scale, 0,    //
      0, 0, 1;
  return j;
}

double utm_lever_arm_scale(const UtmZone& zone, const Eigen::Vector3d& p_utm_m) {
  const UtmInverse g = geodetic_from_utm(zone, p_utm_m(0), p_utm_m(1));
  const double r = std::sqrt(meridian_radius_m(g.lat_rad) * prime_vertical_radius_m(g.lat_rad));
  return g.scale * r / (r + p_utm_m(2));
}

Eigen::Matrix3d enu_from_attitude_axes(const Frame& frame, const Eigen::Vector3d& p_frame_m) {
  switch (frame.kind) {
    case FrameKind::geocentric:
      return Eigen::Matrix3d::Identity();
    case FrameKind::utm: {
      const UtmZone zone{frame.utm_zone, frame.northern};
      const UtmInverse g = geodetic_from_utm(zone, p_frame_m(0), p_frame_m(1));
      const Geodetic at{g.lat_rad, g.lon_rad, p_frame_m(2)};
      const double mu = utm_lever_arm_scale(zone, p_frame_m);
      return ecef_from_enu(g.lat_rad, g.lon_rad).transpose() * ecef_wrt_geodetic(at) *
             geodetic_wrt_utm(zone, p_frame_m) * Eigen::Vector3d(mu, mu, 1).asDiagonal();
    }
    case FrameKind::local: {
      const Geodetic origin{frame.origin_lat, frame.origin_lon, frame.origin_h};
      const Geodetic at = geodetic_from_local(origin, p_frame_m);
      return ecef_from_enu(at.lat_rad, at.lon_rad).transpose() *
             ecef_from_enu(origin.lat_rad, origin.lon_rad);
    }
  }
  return Eigen::Matrix3d::Identity();
}

}  // namespace alidade::models
