// Tests of models/checks/plausibility.hpp on small blocks built by hand:
// each check passes the block as a real project has it and throws (or
// warns) with the record's file:line and the likely cause once the block is
// given the user's mistake. The thresholds are those stated in the check
// files' headers; the test values lie well on either side of them.
#include "alidade/models/checks/plausibility.hpp"
#include "alidade/models/geometry/frames.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <string>
#include <utility>

using namespace alidade::models;

namespace {

constexpr double kDeg = std::numbers::pi / 180;

// Two strips of four photos, 500 m apart along the strip, flown east (track
// azimuth 90 deg) and back west (270 deg), 1000 m above a local frame's
// origin; IMU headings follow the track with a crab of +-1 deg; a camera
// with c = 153 mm; one image observation per photo near the format's centre.
Block two_strip_block() {
  Block block;
  block.frame.kind = FrameKind::local;
  block.cameras.push_back({.id = "cam", .c = 0.153, .where = {"block.adj", 1}});
  // Records whose members are not all defaulted are filled member by member
  // (a designated initializer that leaves one out draws GCC's
  // -Wmissing-field-initializers).
  Mount mount;
  mount.id = "m1";
  mount.camera = 0;
  block.mounts.push_back(mount);
  for (const char* id : {"s1", "s2"}) {
    Strip strip;
    strip.id = id;
    block.strips.push_back(strip);
  }
  Point tie;
  tie.id = "t1";
  tie.approx = Eigen::Vector3d(750, 250, 0);
  block.points.push_back(tie);
  for (int i = 0; i < 8; ++i) {
    const int strip = i / 4, k = i % 4;
    const double east = strip == 0 ? 500.0 * k : 1500.0 - 500.0 * k;
    Photo photo;
    photo.id = std::string("p").append(std::to_string(i));
    photo.mount = 0;
    photo.strip = strip;
    photo.t_s = 10.0 * i;
    photo.where = {"block.adj", 10 + i};
    block.photos.push_back(photo);
    GpsObservation gps;
    gps.photo = i;
    gps.position_m = Eigen::Vector3d(east, 500.0 * strip, 1000);
    block.gps.push_back(gps);
    const double heading = (strip == 0 ? 90.0 : 270.0) + (k % 2 ? 1.0 : -1.0);
    ImuObservation imu;
    imu.photo = i;
    imu.rph_rad = Eigen::Vector3d(0, 0, heading * kDeg);
    imu.where = {"imu.adj", 1 + i};
    block.imu.push_back(imu);
    block.images.push_back({.photo = i,
                            .point = 0,
                            .xy_m = Eigen::Vector2d(0.01, -0.02),
                            .where = {"images.adj", 1 + i}});
  }
  return block;
}

std::string message_of(void (*check)(const Block&), const Block& block) {
  try {
    check(block);
  } catch (const InputError& error) {
    return error.what();
  }
  return {};
}

}  // namespace

TEST_CASE("plausibility: a consistent block passes every check without warnings") {
  const Block block = two_strip_block();
  REQUIRE(check_plausibility(block).empty());
}

TEST_CASE("plausibility: a principal distance outside 1 mm .. 2 m names the unit") {
  Block block = two_strip_block();
  block.cameras[0].c = 153.0;  // 153000 mm read as mm: um meant
  CHECK_THAT(message_of(check_camera_constants, block),
             Catch::StartsWith("block.adj:1: camera cam: principal distance c = 153000 mm") &&
                 Catch::Contains("c given in um or pixels"));
  block.cameras[0].c = 0.153e-3;  // 0.153 read as mm: m meant
  CHECK_THAT(message_of(check_camera_constants, block), Catch::Contains("c given in m or cm"));
  block.cameras[0].c = 0.0035;  // a phone camera, 3.5 mm
  CHECK(message_of(check_camera_constants, block).empty());
}

TEST_CASE("plausibility: a principal point beyond c / 2 from the centre is reported") {
  Block block = two_strip_block();
  block.cameras[0].x0 = block.cameras[0].y0 = 0.115;  // from the corner of a 230 mm format
  CHECK_THAT(message_of(check_camera_constants, block), Catch::Contains("from a corner"));
}

TEST_CASE("plausibility: image coordinates beyond 2.5 c are pixels, not mm") {
  Block block = two_strip_block();
  // A super-wide-angle corner (1.85 c) is accepted.
  block.images[3].xy_m =
      Eigen::Vector2d(1.85 * 0.153 / std::sqrt(2.0), 1.85 * 0.153 / std::sqrt(2.0));
  CHECK(message_of(check_image_coordinates, block).empty());
  // Pixels of 12 um read as mm: 3754 px -> 3.754 m.
  block.images[2].xy_m = Eigen::Vector2d(3.754, 1.609);
  block.images[5].xy_m = Eigen::Vector2d(4.1, 0.2);
  CHECK_THAT(message_of(check_image_coordinates, block),
             Catch::StartsWith("images.adj:3: image coordinates") &&
                 Catch::Contains("(2 image records like it)") && Catch::Contains("pixels or um"));
}

TEST_CASE("plausibility: coordinates of another frame name the frame they look like") {
  Block block = two_strip_block();
  block.frame.kind = FrameKind::geocentric;  // the local values are far from the Earth's surface
  block.points[0].approx = Eigen::Vector3d(415270, 4594762, 276);  // UTM E N h
  CHECK_THAT(message_of(check_frame_coordinates, block),
             Catch::Contains("outside frame geocentric") && Catch::Contains("look like UTM E N h"));
  block.frame.kind = FrameKind::utm;
  block.points[0].approx = Eigen::Vector3d(4781312, 165702, 4204355);  // ECEF
  CHECK_THAT(message_of(check_frame_coordinates, block), Catch::Contains("look geocentric"));
  block.points[0].approx = Eigen::Vector3d(415270, 4594762, 276);
  for (GpsObservation& gps : block.gps) gps.position_m += Eigen::Vector3d(415000, 4594000, 0);
  CHECK(message_of(check_frame_coordinates, block).empty());
}

TEST_CASE("plausibility: a height-only control point is checked on its height alone") {
  Block block = two_strip_block();
  block.frame.kind = FrameKind::utm;
  for (GpsObservation& gps : block.gps) gps.position_m += Eigen::Vector3d(415000, 4594000, 0);
  Point height_control;
  height_control.id = "h1";
  height_control.kind = PointKind::control;
  height_control.given = Eigen::Vector3d(0, 0, 312);
  height_control.observed = {false, false, true};
  block.points[0] = height_control;
  CHECK(message_of(check_frame_coordinates, block).empty());
  block.points[0].given.z() = 4204355;  // an ECEF Z as a height
  CHECK_THAT(message_of(check_frame_coordinates, block), Catch::Contains("point h1"));
}

TEST_CASE("plausibility: IMU headings in gon or radians read as degrees are found from the track") {
  Block block = two_strip_block();
  CHECK(message_of(check_imu_heading_units, block).empty());
  Block gon = block;
  for (ImuObservation& imu : gon.imu) imu.rph_rad *= 1 / 0.9;  // 100 gon read as 100 deg
  CHECK_THAT(message_of(check_imu_heading_units, gon),
             Catch::StartsWith("imu.adj:1: IMU headings do not follow the GPS track") &&
                 Catch::Contains("gon read as degrees"));
  Block radians = block;
  for (ImuObservation& imu : radians.imu) imu.rph_rad *= kDeg;  // 1.57 rad read as 1.57 deg
  CHECK_THAT(message_of(check_imu_heading_units, radians),
             Catch::Contains("radians read as degrees"));
}

TEST_CASE("plausibility: one direction of flight cannot tell a heading unit from a boresight") {
  Block block = two_strip_block();
  block.photos.resize(4);
  block.gps.resize(4);
  block.imu.resize(4);
  for (ImuObservation& imu : block.imu) imu.rph_rad *= 1 / 0.9;
  CHECK(message_of(check_imu_heading_units, block).empty());
}

TEST_CASE("plausibility: suspect records are warnings naming their record") {
  Block block = two_strip_block();
  block.images.erase(block.images.begin() + 2);  // photo p2 keeps its GPS and IMU
  Point unmeasured;
  unmeasured.id = "T999";
  unmeasured.where = {"points.adj", 7};
  block.points.push_back(unmeasured);
  Point fixed_control;
  fixed_control.id = "c1";
  fixed_control.kind = PointKind::control;
  fixed_control.observed = {true, true, true};
  fixed_control.sigma_m = Eigen::Vector3d::Zero();
  fixed_control.where = {"points.adj", 8};
  block.points.push_back(fixed_control);
  const std::pair<const char*, int> requests[] = {
      {"mount.m1.boresight", 20}, {"mount.m1.boresight.kappa", 21}, {"mount.m1.boresightx", 22}};
  for (const auto& [name, line] : requests) {
    EstimateRequest request;
    request.name = name;
    request.where = {"block.adj", line};
    block.estimates.push_back(request);
  }
  const Warnings warnings = find_suspect_records(block);
  REQUIRE(warnings.size() == 5);  // p2; T999 and c1 unmeasured; the overlap; c1 fixed
  CHECK(warnings[0].check == "photo_without_images");
  CHECK_THAT(warnings[0].message, Catch::StartsWith("block.adj:12: photo p2"));
  CHECK(warnings[1].check == "point_not_measured");
  CHECK_THAT(warnings[1].message, Catch::StartsWith("points.adj:7: point T999"));
  CHECK(warnings[3].check == "overlapping_estimates");  // boresightx is another name
  CHECK_THAT(warnings[3].message,
             Catch::StartsWith("block.adj:21: estimate mount.m1.boresight.kappa"));
  CHECK(warnings[4].check == "control_fixed");
}

TEST_CASE("plausibility: a local frame holds points far from its origin, not UTM values") {
  Block block = two_strip_block();  // origin 0 N, 0 E, 0 m
  const Geodetic site{41.5 * kDeg, 2.0 * kDeg, 300.0};
  block.points[0].approx = local_from_geodetic(Geodetic{}, site);  // U follows the curvature
  for (GpsObservation& gps : block.gps) gps.position_m += *block.points[0].approx;
  CHECK(message_of(check_frame_coordinates, block).empty());
  block.points[0].approx = Eigen::Vector3d(415270, 4594762, 276);  // UTM E N h of the site
  CHECK_THAT(message_of(check_frame_coordinates, block),
             Catch::Contains("outside frame local") && Catch::Contains("look like UTM E N h"));
}
