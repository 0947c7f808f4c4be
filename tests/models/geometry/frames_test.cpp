// Tests of models/geometry/frames: round trips, hand values, Jacobians.
#include "alidade/models/geometry/frames.hpp"

#include "alidade/models/geometry/rotation.hpp"

#include <GeographicLib/LocalCartesian.hpp>

#include <Eigen/LU>

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace alidade::models;

namespace {
constexpr double kDeg = std::numbers::pi / 180;
const Geodetic kSite{41.6 * kDeg, 1.9 * kDeg, 2950.0};  // Catalonia, flight height
const UtmZone kZone31{31, true};
}  // namespace

TEST_CASE("frames: round trips and consistency with GeographicLib", "[frames]") {
  const Eigen::Vector3d p = ecef_from_geodetic(kSite);
  const Geodetic g = geodetic_from_ecef(p);
  CHECK(std::abs(g.lat_rad - kSite.lat_rad) < 1e-14);
  CHECK(std::abs(g.lon_rad - kSite.lon_rad) < 1e-14);
  CHECK(std::abs(g.h_m - kSite.h_m) < 1e-8);

  // T is a rotation and agrees with LocalCartesian (ECEF = origin + T enu).
  const Eigen::Matrix3d t = ecef_from_enu(kSite.lat_rad, kSite.lon_rad);
  CHECK((t * t.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-15);
  CHECK(t.determinant() == Approx(1.0).epsilon(1e-15));
  const Eigen::Vector3d enu(120.0, -340.0, 25.0);
  const GeographicLib::LocalCartesian local(kSite.lat_rad / kDeg, kSite.lon_rad / kDeg, kSite.h_m);
  double lat = 0, lon = 0, h = 0;
  local.Reverse(enu(0), enu(1), enu(2), lat, lon, h);
  const Eigen::Vector3d via_local = ecef_from_geodetic({lat * kDeg, lon * kDeg, h});
  CHECK((p + t * enu - via_local).norm() < 1e-7);
  CHECK((local_from_geodetic(kSite, geodetic_from_local(kSite, enu)) - enu).norm() < 1e-8);
  CHECK((ecef_from_ned(kSite.lat_rad, kSite.lon_rad) * ned_from_enu() * enu - t * enu).norm() <
        1e-12);

  // J_geo^gc and its inverse.
  CHECK((ecef_wrt_geodetic(kSite) * geodetic_wrt_ecef(kSite) - Eigen::Matrix3d::Identity()).norm() <
        1e-14);

  // UTM round trip, and J_utm^geo inverts the forward map's k Rz(gamma).
  const UtmProjection u = utm_from_geodetic(kZone31, kSite.lat_rad, kSite.lon_rad);
  const UtmInverse back = geodetic_from_utm(kZone31, u.easting_m, u.northing_m);
  CHECK(std::abs(back.lat_rad - kSite.lat_rad) < 1e-14);
  CHECK(std::abs(back.lon_rad - kSite.lon_rad) < 1e-14);
  CHECK(back.convergence_rad == Approx(u.convergence_rad).epsilon(1e-12));
  CHECK(back.scale == Approx(u.scale).epsilon(1e-14));
  // West of the central meridian (3 deg E) in the northern hemisphere gamma is
  // negative (about (lon - lon0) sin lat), and off the meridian k > k0 = 0.9996.
  CHECK(u.convergence_rad < 0);
  CHECK(u.scale > 0.9996);

  // The UTM IMU chain T^T J_geo^gc J_utm^geo R(mu) is Rz(-gamma) up to the
  // anisotropy |h (M - N)| / (2 M N) = 2950 * 2.2e4 / (2 * 4.1e13) = 8e-7
  // (frames.hpp); tolerance 2e-6. With mu = k (R + h)/R instead the factor
  // would be 1 + 2 h / R = 1 + 9.3e-4 and this check fails.
  Frame frame;
  frame.kind = FrameKind::utm;
  frame.utm_zone = 31;
  const Eigen::Vector3d p_utm(u.easting_m, u.northing_m, kSite.h_m);
  const Eigen::Matrix3d chain = enu_from_attitude_axes(frame, p_utm);
  CHECK((chain - rotation_z(-u.convergence_rad)).cwiseAbs().maxCoeff() < 2e-6);
}

TEST_CASE("frames: hand values", "[frames]") {
  // WGS84: a = 6378137 m, b = a sqrt(1 - e^2) = 6356752.314245 m.
  const Eigen::Vector3d equator = ecef_from_geodetic({0, 0, 0});
  CHECK((equator - Eigen::Vector3d(6378137.0, 0, 0)).norm() < 1e-8);
  const Eigen::Vector3d pole = ecef_from_geodetic({90 * kDeg, 0, 100});
  CHECK(pole(2) == Approx(6356752.314245 + 100).epsilon(1e-12));
  // At (0, 0): east = +Y, north = +Z, up = +X.
  Eigen::Matrix3d t0;
  t0 << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  CHECK((ecef_from_enu(0, 0) - t0).norm() < 1e-15);
  // Radii at the equator: N = a, M = a (1 - e^2) = b^2 / a = 6335439.327 m.
  CHECK(prime_vertical_radius_m(0) == Approx(6378137.0).epsilon(1e-15));
  CHECK(meridian_radius_m(0) == Approx(6356752.314245 * 6356752.314245 / 6378137.0).epsilon(1e-12));
  // UTM zone 31 (central meridian 3 E) at (0, 3 E): E = 500000, N = 0,
  // gamma = 0, k = k0 = 0.9996.
  const UtmProjection u = utm_from_geodetic(kZone31, 0, 3 * kDeg);
  CHECK(u.easting_m == Approx(500000.0).epsilon(1e-15));
  CHECK(std::abs(u.northing_m) < 1e-9);
  CHECK(std::abs(u.convergence_rad) < 1e-15);
  CHECK(u.scale == Approx(0.9996).epsilon(1e-15));
  // mu there at h = 1000 m: R = sqrt(M N) = a sqrt(1 - e^2) = b, so
  // mu = 0.9996 * 6356752.314245 / 6357752.314245 = 0.99944277...
  //    = 0.9996 * (1 - 1000/6357752.314245) = 0.9996 - 1.57223e-4 = 0.999442777.
  CHECK(utm_lever_arm_scale(kZone31, Eigen::Vector3d(500000, 0, 1000)) ==
        Approx(0.9996 * 6356752.314245 / 6357752.314245).epsilon(1e-13));
  // On the central meridian J_utm^geo = diag(1/(k M), 1/(k N cos lat), 1)
  // with rows (lat, lon, h) and columns (E, N, h): dlat/dN and dlon/dE.
  const Eigen::Matrix3d j = geodetic_wrt_utm(kZone31, Eigen::Vector3d(500000, 0, 0));
  CHECK(j(0, 1) ==
        Approx(1 / (0.9996 * 6356752.314245 * 6356752.314245 / 6378137.0)).epsilon(1e-12));
  CHECK(j(1, 0) == Approx(1 / (0.9996 * 6378137.0)).epsilon(1e-12));
  CHECK(std::abs(j(0, 0)) < 1e-22);
  CHECK(j(2, 2) == 1);
}

TEST_CASE("frames: Jacobians equal central differences", "[frames]") {
  const Eigen::Vector3d p = ecef_from_geodetic(kSite);

  // d(lat, lon, h)/d(X, Y, Z), step 10 m. lat, lon rows: entries ~1/R = 1.6e-7,
  // third derivatives ~1/R^3, truncation 100/6/R^3 = 6e-20; GeographicLib's
  // reverse is accurate to about 1e-15 rad, difference error < 1e-16.
  // Tolerance 1e-15 (1e-8 relative). h row: entries ~1, rounding of h at
  // 6.4e6 m is eps * 6.4e6 = 1.4e-9 m, / 20 m = 7e-11; truncation 100/6/R^2 =
  // 4e-13. Tolerance 1e-9.
  {
    const Eigen::Matrix3d analytic = geodetic_wrt_ecef(kSite);
    Eigen::Matrix3d numeric;
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d step = Eigen::Vector3d::Unit(i) * 10.0;
      const Geodetic a = geodetic_from_ecef(p + step), b = geodetic_from_ecef(p - step);
      numeric.col(i) << (a.lat_rad - b.lat_rad) / 20, (a.lon_rad - b.lon_rad) / 20,
          (a.h_m - b.h_m) / 20;
    }
    INFO("analytic\n" << analytic << "\nnumeric\n" << numeric);
    CHECK((analytic - numeric).topRows<2>().cwiseAbs().maxCoeff() < 1e-15);
    CHECK((analytic - numeric).row(2).cwiseAbs().maxCoeff() < 1e-9);
  }
  // d(X, Y, Z)/d(lat, lon, h): steps 1e-7 rad (0.6 m) and 1 m. Rounding of
  // X ~ 6.4e6 m: 1.4e-9 m / 2e-7 = 7e-3 m/rad against entries 6.4e6 m/rad,
  // truncation 1e-14/6 * 6.4e6 = 1e-8; tolerance 0.05 m/rad (8e-9 relative).
  // h column: 1.4e-9 / 2 = 7e-10; tolerance 1e-8.
  {
    const Eigen::Matrix3d analytic = ecef_wrt_geodetic(kSite);
    Eigen::Matrix3d numeric;
    const double steps[3] = {1e-7, 1e-7, 1.0};
    for (int i = 0; i < 3; ++i) {
      Geodetic a = kSite, b = kSite;
      double* fa[3] = {&a.lat_rad, &a.lon_rad, &a.h_m};
      double* fb[3] = {&b.lat_rad, &b.lon_rad, &b.h_m};
      *fa[i] += steps[i];
      *fb[i] -= steps[i];
      numeric.col(i) = (ecef_from_geodetic(a) - ecef_from_geodetic(b)) / (2 * steps[i]);
    }
    INFO("analytic\n" << analytic << "\nnumeric\n" << numeric);
    CHECK((analytic - numeric).leftCols<2>().cwiseAbs().maxCoeff() < 0.05);
    CHECK((analytic - numeric).col(2).cwiseAbs().maxCoeff() < 1e-8);
  }
  // dT/dlat, dT/dlon (T from GeographicLib, derivatives from the trigonometric
  // columns), step 1e-5 rad: truncation h^2/6 = 2e-11, rounding 2.2e-11;
  // tolerance 1e-10.
  {
    const EcefFromEnuDerivatives d = ecef_from_enu_derivatives(kSite.lat_rad, kSite.lon_rad);
    const double h = 1e-5;
    const Eigen::Matrix3d d_lat = (ecef_from_enu(kSite.lat_rad + h, kSite.lon_rad) -
                                   ecef_from_enu(kSite.lat_rad - h, kSite.lon_rad)) /
                                  (2 * h);
    const Eigen::Matrix3d d_lon = (ecef_from_enu(kSite.lat_rad, kSite.lon_rad + h) -
                                   ecef_from_enu(kSite.lat_rad, kSite.lon_rad - h)) /
                                  (2 * h);
    CHECK((d.d_lat - d_lat).cwiseAbs().maxCoeff() < 1e-10);
    CHECK((d.d_lon - d_lon).cwiseAbs().maxCoeff() < 1e-10);
  }
  // dT/dX_i at an ECEF point, step 10 m: entries ~1/R = 1.6e-7; truncation
  // 100/6/R^3 = 6e-20, rounding of T entries (eps) and of lat, lon (1e-15 rad)
  // / 20 m = 5e-17. Tolerance 1e-15 (6e-9 relative).
  {
    const LocalLevel level = local_level_at(p);
    CHECK((level.ecef_from_enu - ecef_from_enu(kSite.lat_rad, kSite.lon_rad)).norm() < 1e-15);
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d step = Eigen::Vector3d::Unit(i) * 10.0;
      const Eigen::Matrix3d numeric =
          (local_level_at(p + step).ecef_from_enu - local_level_at(p - step).ecef_from_enu) / 20;
      INFO("axis " << i);
      CHECK((level.d_ecef[i] - numeric).cwiseAbs().maxCoeff() < 1e-15);
    }
  }
  // J_utm^geo = d(lat, lon, h)/d(E, N, h) from k and gamma against central
  // differences of the reverse projection, step 1 m: entries 1.6e-7 rad/m,
  // truncation 1/6/R^3 < 1e-21, rounding of lat, lon (1e-16 rad) / 2 m.
  // Tolerance 1e-15 (6e-9 relative); this also pins the sign of gamma.
  {
    const UtmProjection u = utm_from_geodetic(kZone31, kSite.lat_rad, kSite.lon_rad);
    const Eigen::Vector3d p_utm(u.easting_m, u.northing_m, kSite.h_m);
    const Eigen::Matrix3d analytic = geodetic_wrt_utm(kZone31, p_utm);
    Eigen::Matrix3d numeric = Eigen::Matrix3d::Zero();
    for (int i = 0; i < 2; ++i) {
      const Eigen::Vector3d step = Eigen::Vector3d::Unit(i);
      const UtmInverse a = geodetic_from_utm(kZone31, p_utm(0) + step(0), p_utm(1) + step(1));
      const UtmInverse b = geodetic_from_utm(kZone31, p_utm(0) - step(0), p_utm(1) - step(1));
      numeric.col(i) << (a.lat_rad - b.lat_rad) / 2, (a.lon_rad - b.lon_rad) / 2, 0;
    }
    numeric(2, 2) = 1;
    INFO("analytic\n" << analytic << "\nnumeric\n" << numeric);
    CHECK((analytic - numeric).cwiseAbs().maxCoeff() < 1e-15);
  }
}
