// Tests of models/photogrammetry/approximations (with models/photogrammetry/gps_imu_orientation,
// models/photogrammetry/space_resection and models/photogrammetry/forward_intersection) on
// hand-built blocks with known truth in the frames local, utm and geocentric (synthetic_block.hpp).
#include "alidade/models/photogrammetry/approximations.hpp"

#include "alidade/models/problem_builder.hpp"
#include "models/synthetic_block.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <string>

using namespace alidade;
using namespace alidade::testing;
using models::FrameKind;
using models::PointKind;

namespace {

EoError largest_eo_error(const SyntheticBlock& s) {
  EoError worst;
  for (size_t p = 0; p < s.block.photos.size(); ++p) {
    REQUIRE(s.block.photos[p].eo);
    const EoError e = eo_error(*s.block.photos[p].eo, s.true_eo[p]);
    worst.position_m = std::max(worst.position_m, e.position_m);
    worst.angle_rad = std::max(worst.angle_rad, e.angle_rad);
  }
  return worst;
}

double largest_point_error_m(const SyntheticBlock& s) {
  double worst = 0;
  for (size_t q = 0; q < s.block.points.size(); ++q) {
    if (s.block.points[q].kind != PointKind::tie) continue;
    REQUIRE(s.block.points[q].approx);
    worst = std::max(worst, (*s.block.points[q].approx - s.true_point_m[q]).cwiseAbs().maxCoeff());
  }
  return worst;
}

}  // namespace

TEST_CASE("approximations: GPS/IMU with the true lever arm and boresight give the true EO",
          "[approximations]") {
  const FrameKind kind = GENERATE(FrameKind::local, FrameKind::utm, FrameKind::geocentric);
  INFO("frame " << frame_name(kind));
  BlockSpec spec;
  spec.frame = kind;
  spec.strips = 2;
  SyntheticBlock s = make_block(spec);
  models::compute_approximations(s.block);

  const EoError e = largest_eo_error(s);
  INFO("eo error " << std::scientific << e.position_m << " m, " << e.angle_rad << " rad");
  // Rounding: geocentric coordinates of 6.4e6 m carry 1e-9 m; the inversions
  // and the models agree to a few of these. Angles: eps times a few.
  CHECK(e.position_m < 1e-8);
  CHECK(e.angle_rad < 1e-13);
  // Tie points by forward intersection from these orientations: rounding of
  // the rays (1e-16 over 1.5 km, 1e-12 m) and of geocentric coordinates.
  const double point_m = largest_point_error_m(s);
  INFO("point error " << std::scientific << point_m << " m");
  CHECK(point_m < 1e-8);
  // Every photo and tie point the adjustment needs has its approximation.
  CHECK_NOTHROW(models::build_problem(s.block));
}

TEST_CASE("approximations: the synchronisation term v dt is taken out of the GPS position",
          "[approximations]") {
  SyntheticBlock s = make_block({});
  auto& mount = s.block.mounts[0];
  mount.sync_s = 0.002;  // 2 ms at 70 m/s: 14 cm
  const Eigen::Vector3d velocity_m_s(70, 1, 0);
  for (size_t p = 0; p < s.block.photos.size(); ++p) {
    s.block.photos[p].velocity_m_s = velocity_m_s;
    s.block.gps[p] =
        predicted_gps(s.block.frame, mount, static_cast<int>(p), s.true_eo[p], velocity_m_s);
    s.block.imu[p] = predicted_imu(s.block.frame, mount, static_cast<int>(p), s.true_eo[p],
                                   s.block.gps[p].position_m);
  }
  models::compute_approximations(s.block);
  // Rounding, as without synchronisation; ignoring v dt would leave 14 cm.
  const EoError e = largest_eo_error(s);
  INFO("eo error " << std::scientific << e.position_m << " m, " << e.angle_rad << " rad");
  CHECK(e.position_m < 1e-8);
  CHECK(e.angle_rad < 1e-13);
}

TEST_CASE("approximations: space resection from control points orients photos without GPS/IMU",
          "[approximations]") {
  const FrameKind kind = GENERATE(FrameKind::local, FrameKind::utm, FrameKind::geocentric);
  INFO("frame " << frame_name(kind));
  BlockSpec spec;
  spec.frame = kind;
  spec.tilt_rad = 0.03;  // 1.7 deg: the level start is not the solution
  spec.strips = 2;       // kappa 0 and pi
  SyntheticBlock s = make_block(spec);
  s.block.gps.clear();
  s.block.imu.clear();
  for (size_t q = 0; q < s.block.points.size(); ++q)
    give_point(s, static_cast<int>(q), PointKind::control);
  models::compute_approximations(s.block);

  // Error-free images: the resection's adjustment converges quadratically
  // to the rounding floor of v^T P v (image_problem.hpp; measured: 2e-13 m,
  // 1.5e-16 rad); the requirement is 1e-6 m and 1e-9 rad.
  const EoError e = largest_eo_error(s);
  INFO("eo error " << std::scientific << e.position_m << " m, " << e.angle_rad << " rad");
  CHECK(e.position_m < 1e-6);
  CHECK(e.angle_rad < 1e-9);
}

TEST_CASE("approximations: photos connected by tie points are oriented round by round",
          "[approximations]") {
  // One strip of photos at e = 0, 900, 1800, 2700 m covering +-1127 m each;
  // photos 2 and 3 have no GPS/IMU and there is no control. Round 1
  // intersects the points seen by photos 0 and 1 (e in -227..1127) and
  // resects photo 2 (673..2927) from them; photo 3 (1573..3827) sees none of
  // them, and is resected in round 2 from the points photos 1 and 2 then
  // intersect (1573..2027).
  const FrameKind kind = GENERATE(FrameKind::local, FrameKind::utm, FrameKind::geocentric);
  INFO("frame " << frame_name(kind));
  BlockSpec spec;
  spec.frame = kind;
  SyntheticBlock s = make_block(spec);
  remove_gps_imu(s.block, 2);
  remove_gps_imu(s.block, 3);
  models::compute_approximations(s.block);

  // Error-free data: each resection and intersection converges
  // quadratically to the rounding floor of v^T P v, and two rounds add two
  // such remainders (measured: 2e-12 m, 1e-15 rad).
  const EoError e = largest_eo_error(s);
  INFO("eo error " << std::scientific << e.position_m << " m, " << e.angle_rad << " rad");
  CHECK(e.position_m < 2e-6);
  CHECK(e.angle_rad < 2e-9);
  const double point_m = largest_point_error_m(s);
  INFO("point error " << std::scientific << point_m << " m");
  CHECK(point_m < 2e-6);
}

TEST_CASE("approximations: a given eo= is kept", "[approximations]") {
  SyntheticBlock s = make_block({});
  models::ExteriorOrientation given = s.true_eo[1];
  given[0] += 0.5;
  given[5] += 0.01;
  s.block.photos[1].eo = given;
  models::compute_approximations(s.block);
  REQUIRE(s.block.photos[1].eo);
  CHECK(*s.block.photos[1].eo == given);
  // The others come from GPS/IMU (rounding, as above).
  CHECK(eo_error(*s.block.photos[0].eo, s.true_eo[0]).position_m < 1e-8);
}

TEST_CASE("approximations: control points with unobserved coordinates get intersected ones",
          "[approximations]") {
  SyntheticBlock s = make_block({});
  give_point(s, 5, PointKind::control);
  auto& height_only = s.block.points[5];
  height_only.observed = {false, false, true};
  height_only.given.head<2>().setZero();  // not observed: must not be used
  models::compute_approximations(s.block);
  REQUIRE(height_only.approx);
  // Planimetry intersected (rounding), height the given one exactly.
  CHECK((height_only.approx->head<2>() - s.true_point_m[5].head<2>()).norm() < 1e-8);
  CHECK(height_only.approx->z() == s.true_point_m[5].z());
}

TEST_CASE("approximations: an unorientable photo is an InputError naming its record",
          "[approximations]") {
  SyntheticBlock s = make_block({});
  remove_gps_imu(s.block, 3);
  // Keep two image points of photo 3: fewer than the 3 a resection needs.
  int kept = 0;
  std::erase_if(s.block.images,
                [&](const models::ImageObservation& i) { return i.photo == 3 && ++kept > 2; });
  try {
    models::compute_approximations(s.block);
    FAIL("no InputError");
  } catch (const models::InputError& e) {
    const std::string what = e.what();
    CAPTURE(what);
    CHECK(e.where().line == 103);
    CHECK(what.rfind("block.adj:103: ", 0) == 0);
    CHECK(what.find("photo '3'") != std::string::npos);
    CHECK(what.find("only 2 of its image points") != std::string::npos);
  }
}

TEST_CASE("approximations: a tie point seen in one photo is an InputError naming its record",
          "[approximations]") {
  SyntheticBlock s = make_block({});
  models::Point lonely;
  lonely.id = "lonely";
  lonely.where = {kFile, 777};
  s.block.points.push_back(lonely);
  models::ImageObservation image;
  image.photo = 0;
  image.point = static_cast<int>(s.block.points.size()) - 1;
  image.xy_m = {0.01, 0.02};
  s.block.images.push_back(image);
  try {
    models::compute_approximations(s.block);
    FAIL("no InputError");
  } catch (const models::InputError& e) {
    const std::string what = e.what();
    CAPTURE(what);
    CHECK(what.rfind("block.adj:777: ", 0) == 0);
    CHECK(what.find("'lonely'") != std::string::npos);
    CHECK(what.find("1 oriented photo") != std::string::npos);
  }
}

TEST_CASE("approximations: a height-only control point without image points is an InputError",
          "[approximations]") {
  SyntheticBlock s = make_block({});
  models::Point height_only;
  height_only.id = "h1";
  height_only.kind = PointKind::control;
  height_only.observed = {false, false, true};
  height_only.given = {0, 0, 200};
  height_only.where = {kFile, 999};
  s.block.points.push_back(height_only);
  try {
    models::compute_approximations(s.block);
    FAIL("no InputError");
  } catch (const models::InputError& e) {
    const std::string what = e.what();
    CAPTURE(what);
    CHECK(what.rfind("block.adj:999: ", 0) == 0);
    CHECK(what.find("no image points") != std::string::npos);
  }
}

TEST_CASE(
    "approximations: a photo with height-only GPS is resected, its unobserved GPS "
    "coordinates never read",
    "[approximations]") {
  // The block of the round-by-round case, with photos 2 and 3 keeping their
  // IMU and a height-only GPS whose unobserved E, N hold values 1e6 m off:
  // used as a full position they would put the photos 1e6 m away. Without a
  // full antenna position they are resected exactly as without GPS/IMU, to
  // the same tolerances.
  const FrameKind kind = GENERATE(FrameKind::local, FrameKind::utm);
  INFO("frame " << frame_name(kind));
  BlockSpec spec;
  spec.frame = kind;
  SyntheticBlock s = make_block(spec);
  for (auto& gps : s.block.gps)
    if (gps.photo == 2 || gps.photo == 3) {
      gps.observed = {false, false, true};
      gps.position_m.x() += 1e6;
      gps.position_m.y() -= 1e6;
    }
  models::compute_approximations(s.block);
  const EoError e = largest_eo_error(s);
  INFO("eo error " << std::scientific << e.position_m << " m, " << e.angle_rad << " rad");
  CHECK(e.position_m < 2e-6);
  CHECK(e.angle_rad < 2e-9);
  CHECK_NOTHROW(models::build_problem(s.block));
}
