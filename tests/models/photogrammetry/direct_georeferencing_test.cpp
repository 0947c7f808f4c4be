// Tests of models/photogrammetry/direct_georeferencing on hand-built blocks with known truth in
// the frames local, utm and geocentric (synthetic_block.hpp).
#include "alidade/models/photogrammetry/direct_georeferencing.hpp"

#include "models/synthetic_block.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace alidade;
using namespace alidade::testing;
using models::FrameKind;
using models::PointKind;

namespace {

// Every fourth point a check point, every seventh (not already check) a control point.
void mark_check_and_control(SyntheticBlock& s) {
  for (int q = 0; q < static_cast<int>(s.block.points.size()); ++q) {
    if (q % 4 == 0)
      give_point(s, q, PointKind::check);
    else if (q % 7 == 0)
      give_point(s, q, PointKind::control);
  }
}

double largest_difference_m(const std::vector<models::PointDifference>& differences) {
  double worst = 0;
  for (const auto& d : differences) {
    REQUIRE(d.difference_m);
    worst = std::max(worst, d.difference_m->cwiseAbs().maxCoeff());
  }
  return worst;
}

}  // namespace

TEST_CASE("direct georeferencing: noise-free GPS/IMU give check points to rounding",
          "[models::direct_georeferencing]") {
  const FrameKind kind = GENERATE(FrameKind::local, FrameKind::utm, FrameKind::geocentric);
  INFO("frame " << frame_name(kind));
  BlockSpec spec;
  spec.frame = kind;
  spec.strips = 2;
  SyntheticBlock s = make_block(spec);
  mark_check_and_control(s);
  const models::DirectGeoreferencing dg = models::direct_georeferencing(s.block);

  for (const auto& eo : dg.eo) CHECK(eo);
  REQUIRE(dg.check.size() > 50);
  REQUIRE(dg.control.size() > 20);
  for (const auto& d : dg.check) CHECK(d.rays >= 2);
  // Rounding: rays of 1e-16 relative over 1.5 km (1e-12 m) and geocentric
  // coordinates of 6.4e6 m (1e-9 m).
  const double check_m = largest_difference_m(dg.check);
  const double control_m = largest_difference_m(dg.control);
  INFO("largest check difference " << std::scientific << check_m << " m, control " << control_m
                                   << " m");
  CHECK(check_m < 1e-8);
  CHECK(control_m < 1e-8);
  // Tie points are intersected too.
  for (size_t q = 0; q < s.block.points.size(); ++q) {
    REQUIRE(dg.point_m[q]);
    CHECK((*dg.point_m[q] - s.true_point_m[q]).cwiseAbs().maxCoeff() < 1e-8);
  }
}

TEST_CASE("direct georeferencing: a boresight error of 1 arcmin displaces the ground by H * 1'",
          "[models::direct_georeferencing]") {
  // Level photos of one strip flown east (R = I in the local frame), true
  // boresight zero; the mount's boresight omega is off by delta = 1 arcmin =
  // pi / 10800 = 2.9089e-4 rad. Then R' = A^-1 P_ned L R_mis' D = D Rx(delta) D
  // = Rx(delta): every camera turns by delta about east, X0' = X_GPS - R' a,
  // and the whole bundle turns rigidly about the antenna line, so the
  // intersected points are P' = X_GPS + Rx(delta) (P - X_GPS). With
  // P - X_GPS = (0, y, -H') in (e, n, u), H' = flying height + lever z =
  // 1500 + 1.2 = 1501.2 m and y the point's north offset from the antenna
  // line (the antennas at n = lever y = -0.05 m):
  //   given - intersected = (0, -H' sin delta + y (1 - cos delta),
  //                            -y sin delta - H' (1 - cos delta))
  //   north:  -1501.2 m * 2.9089e-4 = -0.43669 m for every point,
  //   height: -y * 2.9089e-4 (+-0.26 m at y = +-900 m).
  // The second-order terms y (1 - cos delta) and H' (1 - cos delta) are
  // below 900 m * 4.2e-8 = 4e-5 m and 1501.2 m * 4.2e-8 = 6.4e-5 m; they are
  // left out of the expected values and the tolerance is 2e-4 m.
  BlockSpec spec;
  spec.tilt_rad = 0;
  spec.boresight_rad = Eigen::Vector3d::Zero();
  SyntheticBlock s = make_block(spec);
  mark_check_and_control(s);
  const double delta_rad = std::numbers::pi / 10800;
  s.block.mounts[0].boresight_rad.x() += delta_rad;
  const models::DirectGeoreferencing dg = models::direct_georeferencing(s.block);

  const double expected_north_m = -(kFlyingHeight_m + spec.lever_m_camera.z()) * delta_rad;
  CHECK(expected_north_m == Approx(-0.43669).margin(1e-5));
  REQUIRE(dg.check.size() > 20);
  for (const auto& d : dg.check) {
    REQUIRE(d.difference_m);
    const double y_m = s.level_point_m[d.point].y() - spec.lever_m_camera.y();
    INFO("check point " << s.block.points[d.point].id << " y " << y_m << " m");
    CHECK(std::abs(d.difference_m->x()) < 2e-4);
    CHECK(std::abs(d.difference_m->y() - expected_north_m) < 2e-4);
    CHECK(std::abs(d.difference_m->z() - (-y_m * delta_rad)) < 2e-4);
  }
}

TEST_CASE("direct georeferencing: photos without a full IMU attitude are not oriented",
          "[models::direct_georeferencing]") {
  SyntheticBlock s = make_block({});
  mark_check_and_control(s);
  s.block.imu[1].observed[2] = false;  // heading not observed
  const models::DirectGeoreferencing dg = models::direct_georeferencing(s.block);
  CHECK_FALSE(dg.eo[1]);
  CHECK(dg.eo[0]);
  // A point seen by photos 0 and 1 only has one ray left and is reported,
  // not dropped; the others are intersected to rounding.
  int single_ray = 0;
  for (const auto& d : dg.check) {
    if (d.difference_m) {
      CHECK(d.difference_m->cwiseAbs().maxCoeff() < 1e-8);
      continue;
    }
    ++single_ray;
    CHECK(d.rays < 2);
    CHECK(d.failure.find("oriented photo") != std::string::npos);
  }
  CHECK(single_ray > 0);
}

TEST_CASE("direct georeferencing: control points compare only their given coordinates",
          "[models::direct_georeferencing]") {
  SyntheticBlock s = make_block({});
  give_point(s, 3, PointKind::control);
  s.block.points[3].observed = {false, false, true};
  s.block.points[3].given.z() += 0.25;  // a given height 25 cm above the truth
  const models::DirectGeoreferencing dg = models::direct_georeferencing(s.block);
  REQUIRE(dg.control.size() == 1);
  const models::PointDifference& d = dg.control[0];
  REQUIRE(d.difference_m);
  CHECK(std::isnan(d.difference_m->x()));
  CHECK(std::isnan(d.difference_m->y()));
  CHECK(d.difference_m->z() == Approx(0.25).margin(1e-8));
}

TEST_CASE("check points after an adjustment: intersected with the photos' eo and compared",
          "[models::direct_georeferencing]") {
  const FrameKind kind = GENERATE(FrameKind::local, FrameKind::utm, FrameKind::geocentric);
  INFO("frame " << frame_name(kind));
  BlockSpec spec;
  spec.frame = kind;
  SyntheticBlock s = make_block(spec);
  mark_check_and_control(s);
  // The adjusted orientations: here the truth.
  for (size_t p = 0; p < s.block.photos.size(); ++p) s.block.photos[p].eo = s.true_eo[p];
  // A check point measured in one photo only cannot be intersected.
  models::Point lonely;
  lonely.id = "lonely";
  lonely.kind = PointKind::check;
  lonely.observed = {true, true, true};
  lonely.where = {kFile, 888};
  s.block.points.push_back(lonely);
  models::ImageObservation image;
  image.photo = 0;
  image.point = static_cast<int>(s.block.points.size()) - 1;
  image.xy_m = {0.01, 0.02};
  s.block.images.push_back(image);

  const auto differences = models::intersect_check_points(s.block);
  REQUIRE(differences.size() > 20);
  double worst_m = 0;
  int not_intersected = 0;
  for (const auto& d : differences) {
    CHECK(s.block.points[d.point].kind == PointKind::check);
    if (!d.difference_m) {
      ++not_intersected;
      CHECK(s.block.points[d.point].id == "lonely");
      CHECK(d.rays == 1);
      continue;
    }
    worst_m = std::max(worst_m, d.difference_m->cwiseAbs().maxCoeff());
  }
  CHECK(not_intersected == 1);
  // Rounding, as for direct georeferencing.
  INFO("largest check difference " << std::scientific << worst_m << " m");
  CHECK(worst_m < 1e-8);

  SECTION("a shifted block shifts the check points") {
    // Every photo 10 cm east (its local-level east in geocentric) moves every
    // intersected point by the same 10 cm.
    const Eigen::Vector3d shift_m(0.10, 0, 0);
    for (auto& photo : s.block.photos) {
      auto& eo = *photo.eo;
      Eigen::Vector3d x0(eo[0], eo[1], eo[2]);
      if (kind == FrameKind::geocentric) {
        const auto level = models::local_level_at(x0);
        x0 += level.ecef_from_enu * shift_m;
      } else {
        x0 += shift_m;
      }
      eo[0] = x0.x(), eo[1] = x0.y(), eo[2] = x0.z();
    }
    for (const auto& d : models::intersect_check_points(s.block)) {
      if (!d.difference_m) continue;
      // given - intersected = -shift. In geocentric the photos' east
      // directions differ from the point's by up to 3 km / 6400 km = 5e-4
      // rad (0.05 mm of the 10 cm), and the attitude, relative to local
      // level at X0, turns by 0.1 m * 1.6e-7 rad/m (0.02 mm over 1.5 km);
      // tolerance 0.1 mm.
      CHECK((*d.difference_m + shift_m).cwiseAbs().maxCoeff() < 1e-4);
    }
  }
}

TEST_CASE("direct georeferencing: a photo whose GPS lacks a coordinate is not oriented",
          "[models::direct_georeferencing]") {
  BlockSpec spec;
  spec.frame = FrameKind::local;
  SyntheticBlock s = make_block(spec);
  REQUIRE(s.block.gps.size() > 2);
  s.block.gps[1].observed = {true, true, false};   // planimetric only
  s.block.gps[2].observed = {false, false, true};  // height only
  const models::DirectGeoreferencing dg = models::direct_georeferencing(s.block);
  for (int p = 0; p < static_cast<int>(s.block.photos.size()); ++p) {
    INFO("photo " << p);
    const bool partial = p == s.block.gps[1].photo || p == s.block.gps[2].photo;
    CHECK(dg.eo[p].has_value() == !partial);
  }
}
