// Tests of models/geometry/map_frame_block: a UTM block into its Cartesian
// map frame and back, the grid-relative attitude convention, the sigma
// transformation and the InputError for a partial GPS observation.
#include "alidade/models/geometry/map_frame_block.hpp"

#include "alidade/models/geometry/rotation.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace alidade::models;

namespace {

Block utm_block() {
  Block block;
  block.frame.kind = FrameKind::utm;
  block.frame.utm_zone = 31;
  Photo photo;
  photo.id = "p1";
  photo.eo = std::array<double, 6>{414000.0, 4605000.0, 1100.0, 0.02, -0.01, 1.2};
  block.photos.push_back(photo);
  Point control;
  control.id = "c1";
  control.kind = PointKind::control;
  control.given = Eigen::Vector3d(416000.0, 4603000.0, 320.0);
  control.observed = {true, true, true};
  control.sigma_m = Eigen::Vector3d(0.02, 0.02, 0.03);
  block.points.push_back(control);
  GpsObservation gps;
  gps.photo = 0;
  gps.position_m = Eigen::Vector3d(414000.5, 4605000.2, 1101.2);
  block.gps.push_back(gps);
  return block;
}

}  // namespace

TEST_CASE("map frame block: a utm block into the Cartesian frame and back", "[map_frame]") {
  const Block utm = utm_block();
  const MapFrame map = block_map_frame(utm);
  const Block local = cartesian_block(utm, map);
  CHECK(local.frame.kind == FrameKind::local);
  // The GPS antenna lies |(0.5, 0.2, 1.2)| = 1.31529 m from the photo in both
  // frames, up to the point scale (|k - 1| < 4e-4 here, 5e-4 m over 1.3 m).
  const auto& eo = *local.photos[0].eo;
  const Eigen::Vector3d centre(eo[0], eo[1], eo[2]);
  CHECK(std::abs((local.gps[0].position_m - centre).norm() - std::sqrt(1.73)) < 1e-3);

  // Back: the same coordinates and attitudes (round trip through
  // GeographicLib, 1e-8 m and 1e-12 rad).
  Block back = utm;
  utm_estimates(local, map, back);
  for (int c = 0; c < 3; ++c)
    CHECK(std::abs((*back.photos[0].eo)[c] - (*utm.photos[0].eo)[c]) < 1e-8);
  for (int c = 3; c < 6; ++c)
    CHECK(std::abs((*back.photos[0].eo)[c] - (*utm.photos[0].eo)[c]) < 1e-12);

  // Sigmas: equal in E and N, so the local horizontal sigmas are sigma
  // (R + h) / (R k), R = N east and M north (a grid metre at height h is
  // (R + h)/(R k) metres), and the height sigma is kept (the tilt of the
  // grid's h axis against the local frame, 3e-4 rad, changes it by 1e-7).
  const UtmInverse g = geodetic_from_utm(map.zone(), 416000.0, 4603000.0);
  const double n = prime_vertical_radius_m(g.lat_rad), m = meridian_radius_m(g.lat_rad);
  CHECK(local.points[0].sigma_m(0) == Approx(0.02 * (n + 320) / (n * g.scale)).epsilon(1e-6));
  CHECK(local.points[0].sigma_m(1) == Approx(0.02 * (m + 320) / (m * g.scale)).epsilon(1e-6));
  CHECK(local.points[0].sigma_m(2) == Approx(0.03).epsilon(1e-6));
}

TEST_CASE("map frame block: grid attitudes are the local ones turned by the convergence",
          "[map_frame]") {
  const Block utm = utm_block();
  const MapFrame map = block_map_frame(utm);
  const Eigen::Vector3d p_utm(414000.0, 4605000.0, 1100.0);
  const Eigen::Vector3d opk(0.02, -0.01, 1.2);
  const Eigen::Vector3d local = local_attitude_from_grid(map, p_utm, opk);
  CHECK((grid_attitude_from_local(map, p_utm, local) - opk).norm() < 1e-13);
  // Near the block centre the local axes are the local-level axes and the
  // grid is turned by gamma: a nadir photo's kappa changes by -gamma
  // (convergence changes by 1.6e-7 rad per metre from the origin; tolerance 1e-3 rad
  // for the 2 km between the photo and the centre).
  const double gamma = geodetic_from_utm(map.zone(), p_utm(0), p_utm(1)).convergence_rad;
  const Eigen::Vector3d nadir = local_attitude_from_grid(map, p_utm, {0, 0, 1.2});
  CHECK(std::abs(wrap_angle(nadir(2) - (1.2 - gamma))) < 1e-3);
  CHECK(std::abs(gamma) > 0.01);
}

TEST_CASE("map frame block: a planimetric GPS observation is an InputError", "[map_frame]") {
  Block utm = utm_block();
  utm.gps[0].observed = {true, true, false};
  const MapFrame map = block_map_frame(utm);
  CHECK_THROWS_AS(cartesian_block(utm, map), InputError);
}

TEST_CASE("map frame block: a full GPS covariance becomes J^-1 C J^-T with its correlations",
          "[map_frame]") {
  Block utm = utm_block();
  Eigen::Matrix3d c_utm;
  c_utm << 0.0016, 0.0006, -0.0003, 0.0006, 0.0025, 0.0002, -0.0003, 0.0002, 0.0064;
  utm.gps[0].covariance_m2 = c_utm;
  const MapFrame map = block_map_frame(utm);
  const Block local = cartesian_block(utm, map);
  REQUIRE(local.gps[0].covariance_m2);
  // d(local)/d(E, N, h) by central differences of the conversion itself (a
  // second formulation of the Jacobian the conversion inverts); steps of 1 m
  // leave a truncation error of about 1e-7 relative (the projection's
  // second derivatives over 1 m against the 6400 km earth radius).
  const Eigen::Vector3d p = utm.gps[0].position_m;
  Eigen::Matrix3d j;
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d step = Eigen::Vector3d::Zero();
    step(k) = 1.0;
    j.col(k) = (map.local_from_utm(p + step) - map.local_from_utm(p - step)) / 2.0;
  }
  const Eigen::Matrix3d expected = j * c_utm * j.transpose();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      CHECK((*local.gps[0].covariance_m2)(r, c) == Approx(expected(r, c)).epsilon(1e-6));
  // The correlations survive: E and N are correlated by 0.3 in the input.
  const Eigen::Matrix3d& c_local = *local.gps[0].covariance_m2;
  CHECK(c_local(0, 1) / std::sqrt(c_local(0, 0) * c_local(1, 1)) == Approx(0.3).margin(0.05));
}
