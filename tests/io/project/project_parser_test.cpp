// Tests of io/project/project_parser: every record of docs/project-format.md into the
// right Block field with its SI value, the format's lexical rules, includes
// and units scope, and the malformed corpus (tests/io/project/malformed): each
// project fails with an InputError that names the right file:line and the
// offending token, and no input crashes the parser.
#include "alidade/io/project/project_parser.hpp"

#include "alidade/models/input_error.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using alidade::io::parse_project;
using alidade::io::parse_project_text;
using alidade::models::Block;
using alidade::models::InputError;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kGon = std::numbers::pi / 200.0;

const fs::path kTestDir = fs::path(ALIDADE_SOURCE_DIR) / "tests" / "io" / "project";

Catch::Detail::Approx exactly(double value) {
  return Approx(value).epsilon(1e-12).margin(1e-15);
}

// A camera, a mount, a photo and a point, as lines 1..4.
const std::string kPrelude =
    "camera rmk c=153.0\nmount m1 camera=rmk\nphoto 1001 mount=m1 t=0\npoint p1\n";

Block parse(const std::string& text) {
  return parse_project_text(text, "test.adj");
}

// The message of the InputError that parsing `text` throws.
std::string error_of(const std::string& text, const alidade::io::IncludeReader& read_include = {}) {
  try {
    parse_project_text(text, "test.adj", read_include);
  } catch (const InputError& error) {
    return error.what();
  }
  FAIL("no InputError for:\n" << text);
  return {};
}

std::string error_of_file(const fs::path& path) {
  try {
    parse_project(path);
  } catch (const InputError& error) {
    return error.what();
  }
  FAIL("no InputError for " << path);
  return {};
}

// In-memory files for include tests.
alidade::io::IncludeReader files(std::map<std::string, std::string> contents) {
  return [contents](const fs::path& path) -> std::optional<std::string> {
    const auto found = contents.find(path.string());
    if (found == contents.end()) return std::nullopt;
    return found->second;
  };
}

struct TemporaryDirectory {
  TemporaryDirectory() {
    path = fs::temp_directory_path() /
           ("alidade-parser-test-" + std::to_string(std::random_device{}()));
    fs::create_directories(path);
  }
  ~TemporaryDirectory() { fs::remove_all(path); }
  fs::path write(const std::string& name, const std::string& bytes) const {
    std::ofstream(path / name, std::ios::binary) << bytes;
    return path / name;
  }
  fs::path path;
};

}  // namespace

TEST_CASE("complete project: every record into its Block field in SI units") {
  const Block block = parse_project(kTestDir / "projects" / "complete" / "main.adj");

  CHECK(block.title == "Test block # not a comment");
  CHECK(block.frame.kind == alidade::models::FrameKind::utm);
  CHECK(block.frame.utm_zone == 31);
  CHECK(block.frame.northern);

  REQUIRE(block.cameras.size() == 1);
  const auto& camera = block.cameras[0];
  CHECK(camera.id == "rmk");
  CHECK(camera.c == exactly(0.153012));  // mm: the included file's units ended with it
  CHECK(camera.x0 == exactly(1e-5));
  CHECK(camera.y0 == exactly(-2e-5));
  CHECK(camera.k1 == exactly(10.0));  // 1e-5 mm^-2 = 10 m^-2
  CHECK(camera.k2 == exactly(-2000.0));
  CHECK(camera.k3 == exactly(3e5));
  CHECK(camera.p1 == exactly(1e-3));
  CHECK(camera.p2 == exactly(-2e-3));
  CHECK(camera.where.line == 9);

  REQUIRE(block.mounts.size() == 1);
  const auto& mount = block.mounts[0];
  CHECK(mount.camera == 0);
  CHECK(mount.lever_m_camera.x() == exactly(0.10));
  CHECK(mount.lever_m_camera.y() == exactly(-0.20));
  CHECK(mount.lever_m_camera.z() == exactly(1.5));
  CHECK(mount.boresight_rad.x() == exactly(0.01 * kDeg));
  CHECK(mount.boresight_rad.y() == exactly(-(4.0 / 60 + 25.57 / 3600) * kDeg));
  CHECK(mount.boresight_rad.z() == exactly(0.5 * kGon));

  REQUIRE(block.strips.size() == 3);
  CHECK(block.strips[0].t0_mode == alidade::models::StripT0::first);
  CHECK(block.strips[0].t0_s == exactly(1000.0));
  CHECK(block.strips[1].t0_mode == alidade::models::StripT0::mean);
  CHECK(block.strips[1].t0_s == exactly(2002.0));
  CHECK(block.strips[2].t0_mode == alidade::models::StripT0::given);
  CHECK(block.strips[2].t0_s == exactly(1000.5));

  REQUIRE(block.photos.size() == 5);
  const auto& photo = block.photos[0];
  CHECK(photo.id == "1001");
  CHECK(photo.mount == 0);
  CHECK(photo.strip == 0);
  CHECK(photo.t_s == exactly(1000.0));
  REQUIRE(photo.eo);
  CHECK((*photo.eo)[0] == exactly(430000.0));
  CHECK((*photo.eo)[2] == exactly(1500.0));
  CHECK((*photo.eo)[3] == exactly(0.0));
  CHECK((*photo.eo)[5] == exactly(std::numbers::pi / 2));
  REQUIRE(photo.velocity_m_s);
  CHECK(photo.velocity_m_s->x() == exactly(60.0));
  CHECK(photo.velocity_m_s->z() == exactly(-0.1));
  CHECK_FALSE(block.photos[1].eo);
  CHECK(block.photos[4].strip == 2);

  REQUIRE(block.points.size() == 5);
  const auto& tie = block.points[0];
  CHECK(tie.kind == alidade::models::PointKind::tie);
  REQUIRE(tie.approx);
  CHECK(tie.approx->z() == exactly(250.0));
  CHECK_FALSE(block.points[1].approx);
  const auto& control = block.points[2];
  CHECK(control.kind == alidade::models::PointKind::control);
  CHECK(control.given.x() == exactly(430000.123));
  CHECK(control.observed == std::array{true, true, true});
  CHECK(control.sigma_m.x() == exactly(0.02));
  CHECK(control.sigma_m.z() == exactly(0.05));
  const auto& height = block.points[3];
  CHECK(height.observed == std::array{false, false, true});
  CHECK(height.given.z() == exactly(249.5));
  CHECK(height.sigma_m.x() == -1);
  CHECK(height.sigma_m.z() == exactly(0.03));
  const auto& check = block.points[4];
  CHECK(check.kind == alidade::models::PointKind::check);
  CHECK(check.given.z() == exactly(252.0));

  REQUIRE(block.images.size() == 4);
  const auto& image = block.images[0];
  CHECK(image.photo == 0);
  CHECK(image.point == 0);
  CHECK(image.xy_m.x() == exactly(10500e-6));  // um in the included file
  CHECK(image.xy_m.y() == exactly(-20250.5e-6));
  CHECK(image.sigma_m.x() == -1);
  CHECK(image.where.file == (kTestDir / "projects" / "complete" / "sub dir" / "observations.adj")
                                .lexically_normal()
                                .string());
  CHECK(image.where.line == 3);
  CHECK(block.images[1].point == 4);  // a check point's image is kept
  CHECK(block.images[1].sigma_m.y() == exactly(3e-6));
  CHECK(block.images[2].sigma_m.x() == exactly(2e-6));
  CHECK(block.images[2].sigma_m.y() == exactly(4e-6));
  CHECK(block.images[3].photo == 2);

  REQUIRE(block.gps.size() == 1);
  CHECK(block.gps[0].photo == 0);
  CHECK(block.gps[0].position_m.z() == exactly(1501.3));
  CHECK(block.gps[0].sigma_m.z() == exactly(0.10));

  REQUIRE(block.imu.size() == 2);
  CHECK(block.imu[0].rph_rad.x() == exactly(0.5 * kGon));
  CHECK(block.imu[0].rph_rad.z() == exactly(-(4.0 / 60 + 25.57 / 3600) * kDeg));
  CHECK(block.imu[0].sigma_rad.y() == exactly(0.005 * kDeg));
  CHECK(block.imu[1].photo == 1);
  CHECK(block.imu[1].observed == std::array{false, false, true});
  CHECK(block.imu[1].rph_rad.z() == exactly(100 * kGon));
  CHECK(block.imu[1].sigma_rad.z() == exactly(0.01 * kGon));

  CHECK(block.sigmas.image_m == Eigen::Vector2d::Constant(4e-6));
  CHECK(block.sigmas.gps_m == Eigen::Vector3d::Constant(0.08));
  CHECK(block.sigmas.imu_rad.y() == exactly(0.004 * kDeg));
  CHECK(block.sigmas.control_m == Eigen::Vector3d::Constant(0.03));

  REQUIRE(block.estimates.size() == 6);
  CHECK(block.estimates[0].name == "camera.rmk.c");
  CHECK_FALSE(block.estimates[0].sigma);
  CHECK(block.estimates[1].name == "mount.m1.lever.x");
  CHECK(*block.estimates[1].sigma == exactly(0.1));
  CHECK(block.estimates[3].name == "mount.m1.lever.z");
  CHECK(*block.estimates[3].sigma == exactly(0.2));
  CHECK(block.estimates[4].name == "mount.m1.boresight");
  CHECK(block.estimates[5].name == "datum.scale");
  CHECK(*block.estimates[5].sigma == exactly(1e-5));

  CHECK(block.gps_drift.scope == alidade::models::DriftScope::strip);
  CHECK(block.gps_drift.shift);
  CHECK(block.gps_drift.velocity);
  CHECK(block.imu_drift.scope == alidade::models::DriftScope::block);
  CHECK(block.imu_drift.offset);
  CHECK_FALSE(block.imu_drift.rate);
  CHECK(block.imu_drift.angles == std::array{true, true, false});
  CHECK(block.datum.shift);
  CHECK_FALSE(block.datum.scale);
  CHECK(block.datum.rotation);

  CHECK(block.adjust.iterations == 30);
  CHECK(block.adjust.tolerance == exactly(1e-10));
  CHECK(block.adjust.vce);
  CHECK(block.adjust.snooping);
  CHECK(block.adjust.alpha == exactly(0.01));
  CHECK(block.adjust.beta == exactly(0.1));
  CHECK(block.adjust.robust == alidade::models::Robust::huber);
}

TEST_CASE("defaults: units, sigmas and adjust settings when the project gives none") {
  const Block block = parse(kPrelude + "image 1001 p1 12.5 -3\n");
  CHECK(block.frame.kind == alidade::models::FrameKind::local);
  CHECK(block.images[0].xy_m.x() == exactly(0.0125));  // image default mm
  CHECK(block.cameras[0].c == exactly(0.153));
  CHECK(block.photos[0].mount == 0);
  CHECK(block.adjust.iterations == 20);
  CHECK(block.adjust.tolerance == exactly(1e-8));
  CHECK(block.adjust.alpha == exactly(0.001));
  CHECK(block.adjust.beta == exactly(0.20));
  CHECK(block.gps_drift.scope == alidade::models::DriftScope::none);
}

TEST_CASE("adjust robust=huber:K and danish:C set the weight function's constant") {
  const Block huber = parse(kPrelude + "adjust robust=huber:2.5\n");
  CHECK(huber.adjust.robust == alidade::models::Robust::huber);
  REQUIRE(huber.adjust.robust_constant);
  CHECK(*huber.adjust.robust_constant == exactly(2.5));
  const Block danish = parse(kPrelude + "adjust robust=danish:2\n");
  CHECK(danish.adjust.robust == alidade::models::Robust::danish);
  REQUIRE(danish.adjust.robust_constant);
  CHECK(*danish.adjust.robust_constant == exactly(2.0));
  // Without a constant the function keeps its default (none stored).
  CHECK_FALSE(parse(kPrelude + "adjust robust=danish\n").adjust.robust_constant);
  CHECK_FALSE(parse(kPrelude + "adjust robust=huber\n").adjust.robust_constant);
}

TEST_CASE("adjust robust= with a bad constant fails at file:line naming the token") {
  for (const std::string token :
       {"robust=huber:0", "robust=huber:x", "robust=huber:", "robust=danish:-3", "robust=danish:2x",
        "robust=danish:inf", "robust=off:2"}) {
    INFO(token);
    const std::string message = error_of(kPrelude + "adjust " + token + "\n");
    CHECK_THAT(message, Catch::StartsWith("test.adj:5: "));
    CHECK_THAT(message, Catch::Contains("(got '" + token + "')"));
  }
  CHECK_THAT(error_of(kPrelude + "adjust robust=huber:0\n"),
             Catch::Contains("expected robust=huber:K with K > 0"));
  CHECK_THAT(error_of(kPrelude + "adjust robust=danish:x\n"),
             Catch::Contains("expected robust=danish:C with C > 0"));
}

TEST_CASE("units: every unit of every kind, explicit units over defaults") {
  const Block block = parse(
      "units length=cm image=um angle=gon\n"
      "point a 1 2 3\n"
      "point b 1m 2mm 3um\n"
      "camera c c=150000 x0=1mm y0=0.001cm\n"
      "mount m camera=c boresight=1deg,1rad,1\n"
      "mount n camera=c boresight=1mrad,1arcsec,1arcmin sync=0.5s\n"
      "units length=m angle=rad\n"
      "point d 1 0 0\n"
      "mount o camera=c boresight=1,0,0\n");
  CHECK(block.points[0].approx->x() == exactly(0.01));
  CHECK(block.points[0].approx->z() == exactly(0.03));
  CHECK(block.points[1].approx->x() == exactly(1.0));
  CHECK(block.points[1].approx->y() == exactly(0.002));
  CHECK(block.points[1].approx->z() == exactly(3e-6));
  CHECK(block.cameras[0].c == exactly(0.15));
  CHECK(block.cameras[0].x0 == exactly(1e-3));
  CHECK(block.cameras[0].y0 == exactly(1e-5));
  CHECK(block.mounts[0].boresight_rad.x() == exactly(kDeg));
  CHECK(block.mounts[0].boresight_rad.y() == exactly(1.0));
  CHECK(block.mounts[0].boresight_rad.z() == exactly(kGon));  // the last has no unit: default
  CHECK(block.mounts[1].boresight_rad.x() == exactly(1e-3));
  CHECK(block.mounts[1].boresight_rad.y() == exactly(std::numbers::pi / 648000));
  CHECK(block.mounts[1].boresight_rad.z() == exactly(std::numbers::pi / 10800));
  CHECK(block.mounts[1].sync_s == exactly(0.5));
  CHECK(block.points[2].approx->x() == exactly(1.0));  // a later units record takes over
  CHECK(block.mounts[2].boresight_rad.x() == exactly(1.0));
}

TEST_CASE("units scope: an included file inherits the defaults; its units end with it") {
  const auto read = files({{"obs.adj", "image 1001 p1 1 2\nunits image=um\nimage 1001 p2 1 2\n"}});
  const Block block = parse_project_text(
      kPrelude + "point p2\nunits image=cm\ninclude obs.adj\nimage 1001 p3 1 2\npoint p3\n",
      "test.adj", read);
  REQUIRE(block.images.size() == 3);
  CHECK(block.images[0].xy_m.x() == exactly(0.01));  // cm, inherited at the include line
  CHECK(block.images[1].xy_m.x() == exactly(1e-6));  // um, set inside obs.adj
  CHECK(block.images[2].xy_m.x() == exactly(0.01));  // back in test.adj: cm again
  CHECK(block.images[1].where.file == "obs.adj");
  CHECK(block.images[1].where.line == 3);
}

TEST_CASE("D:M:S angles") {
  const Block block = parse(kPrelude +
                            "imu 1001 -0:04:25.57 10:30:00 +359:59:59.5\n"
                            "frame local 41:23:00 2:10:30.5 120\n");
  const auto& rph = block.imu[0].rph_rad;
  CHECK(rph.x() == exactly(-(4.0 / 60 + 25.57 / 3600) * kDeg));
  CHECK(rph.y() == exactly(10.5 * kDeg));
  CHECK(rph.z() == exactly((359 + 59.0 / 60 + 59.5 / 3600) * kDeg));
  CHECK(block.frame.origin_lat == exactly((41 + 23.0 / 60) * kDeg));
  CHECK(block.frame.origin_lon == exactly((2 + 10.0 / 60 + 30.5 / 3600) * kDeg));
  CHECK(block.frame.origin_h == exactly(120.0));
  // D:M:S is in degrees whatever the default angle unit.
  const Block gon = parse(kPrelude + "units angle=gon\nimu 1001 1:00:00 0 0\n");
  CHECK(gon.imu[0].rph_rad.x() == exactly(kDeg));
}

TEST_CASE("vectors: trailing unit, one value for all, per-kind units in eo") {
  const Block block = parse(
      "camera c c=150\n"
      "mount a camera=c lever=5,6,7cm\n"
      "mount b camera=c lever=5mm,6,7cm\n"
      "mount d camera=c lever=0.25\n"
      "photo 1 mount=a eo=100,200,300,1,2,3gon\n"
      "photo 2 mount=a eo=100,200,30000cm,1,2,3\n"
      "photo 3 mount=a eo=0\n");
  CHECK(block.mounts[0].lever_m_camera.x() == exactly(0.05));
  CHECK(block.mounts[0].lever_m_camera.z() == exactly(0.07));
  CHECK(block.mounts[1].lever_m_camera.x() == exactly(0.005));
  CHECK(block.mounts[1].lever_m_camera.y() == exactly(0.06));
  CHECK(block.mounts[2].lever_m_camera.y() == exactly(0.25));
  const auto& eo1 = *block.photos[0].eo;
  CHECK(eo1[0] == exactly(100.0));  // the gon of kappa does not reach X, Y, Z
  CHECK(eo1[3] == exactly(kGon));
  CHECK(eo1[5] == exactly(3 * kGon));
  const auto& eo2 = *block.photos[1].eo;
  CHECK(eo2[0] == exactly(1.0));  // cm on Z applies to X and Y
  CHECK(eo2[2] == exactly(300.0));
  CHECK(eo2[3] == exactly(kDeg));
  CHECK(block.photos[2].eo->at(4) == 0);
}

TEST_CASE("sigma record: a vector per group, or one value for every component") {
  const Block block = parse(kPrelude +
                            "sigma image=3um,4um gps=0.05,0.05,0.08m imu=0.003,0.003,0.005deg "
                            "control=2,2,3cm\n");
  CHECK(block.sigmas.image_m.x() == exactly(3e-6));
  CHECK(block.sigmas.image_m.y() == exactly(4e-6));
  CHECK(block.sigmas.gps_m.x() == exactly(0.05));
  CHECK(block.sigmas.gps_m.z() == exactly(0.08));
  CHECK(block.sigmas.imu_rad.x() == exactly(0.003 * kDeg));
  CHECK(block.sigmas.imu_rad.z() == exactly(0.005 * kDeg));
  CHECK(block.sigmas.control_m.y() == exactly(0.02));
  CHECK(block.sigmas.control_m.z() == exactly(0.03));

  const Block single = parse(kPrelude + "sigma image=3um imu=0.01\n");
  CHECK(single.sigmas.image_m.y() == exactly(3e-6));
  CHECK(single.sigmas.imu_rad.z() == exactly(0.01 * kDeg));
  CHECK(single.sigmas.gps_m == Eigen::Vector3d::Constant(0.05));  // not given: the default

  CHECK_THAT(error_of(kPrelude + "sigma gps=0.05,0.08\n"),
             Catch::Contains("test.adj:5: expected 3 comma-separated values or one value"));
  CHECK_THAT(error_of(kPrelude + "sigma gps=0.05,0,0.08\n"),
             Catch::Contains("test.adj:5: expected gps > 0"));
  CHECK_THAT(error_of(kPrelude + "sigma image=3um,-\n"), Catch::Contains("test.adj:5: "));
}

TEST_CASE("cov= on gps, imu and control: the upper triangle in the record's squared units") {
  const Block block = parse(kPrelude +
                            "units length=cm angle=deg\n"
                            "gps 1001 10 20 30 cov=4,1,0.5,9,-2,16\n"
                            "imu 1001 1 2 3 cov=0.01,0.002,0,0.02,0,0.04\n"
                            "control c1 10 20 30 cov=1,0,0,1,0.5,4\n");
  const double cm2 = 1e-4, deg2 = kDeg * kDeg;
  REQUIRE(block.gps[0].covariance_m2);
  const Eigen::Matrix3d& gps = *block.gps[0].covariance_m2;
  CHECK(gps(0, 0) == exactly(4 * cm2));
  CHECK(gps(0, 1) == exactly(1 * cm2));
  CHECK(gps(1, 0) == exactly(1 * cm2));
  CHECK(gps(2, 0) == exactly(0.5 * cm2));
  CHECK(gps(1, 1) == exactly(9 * cm2));
  CHECK(gps(2, 1) == exactly(-2 * cm2));
  CHECK(gps(2, 2) == exactly(16 * cm2));
  REQUIRE(block.imu[0].covariance_rad2);
  CHECK((*block.imu[0].covariance_rad2)(1, 0) == exactly(0.002 * deg2));
  CHECK((*block.imu[0].covariance_rad2)(2, 2) == exactly(0.04 * deg2));
  REQUIRE(block.points[1].covariance_m2);
  CHECK((*block.points[1].covariance_m2)(2, 1) == exactly(0.5 * cm2));
  CHECK((*block.points[1].covariance_m2)(2, 2) == exactly(4 * cm2));
  CHECK_FALSE(parse(kPrelude + "gps 1001 1 2 3\n").gps[0].covariance_m2);
}

TEST_CASE("cov= errors name file:line and the cov= value") {
  // |correlation| = 3 / sqrt(4 * 1) = 1.5 > 1: not positive definite.
  CHECK_THAT(error_of(kPrelude + "gps 1001 1 2 3 cov=4,3,0,1,0,1\n"),
             Catch::Contains("test.adj:5: cov= is not positive definite") &&
                 Catch::Contains("(got 'cov=4,3,0,1,0,1')"));
  // Singular: X and Y perfectly correlated.
  CHECK_THAT(error_of(kPrelude + "imu 1001 1 2 3 cov=1,1,0,1,0,1\n"),
             Catch::Contains("test.adj:5: cov= is not positive definite"));
  CHECK_THAT(error_of(kPrelude + "control c 1 2 3 cov=-1,0,0,1,0,1\n"),
             Catch::Contains("test.adj:5: cov= is not positive definite"));
  CHECK_THAT(error_of(kPrelude + "gps 1001 1 2 3 cov=1,0,0,1,0\n"),
             Catch::Contains("test.adj:5: expected cov= six comma-separated numbers"));
  CHECK_THAT(error_of(kPrelude + "gps 1001 1 2 3 cov=1,0,0,1,0,1,0\n"),
             Catch::Contains("test.adj:5: expected cov= six comma-separated numbers"));
  CHECK_THAT(error_of(kPrelude + "gps 1001 1 2 3 sigma=0.1 cov=1,0,0,1,0,1\n"),
             Catch::Contains("test.adj:5: give either sigma= or cov="));
  CHECK_THAT(error_of(kPrelude + "gps 1001 1 2 - cov=1,0,0,1,0,1\n"),
             Catch::Contains("test.adj:5: cov= needs all three components observed"));
  CHECK_THAT(error_of(kPrelude + "control c - 2 3 cov=1,0,0,1,0,1\n"),
             Catch::Contains("test.adj:5: cov= needs all three components observed"));
  CHECK_THAT(error_of(kPrelude + "gps 1001 1 2 3 cov=1,0,0,1cm,0,1\n"),
             Catch::Contains("test.adj:5: "));
}

TEST_CASE("not observed: '-' in coordinates and sigmas") {
  const Block block = parse(kPrelude +
                            "control h - - 100\n"
                            "control e 10 20 - sigma=0.01\n"
                            "control f 10 20 30 sigma=0.01,0.01,-\n"
                            "control g 10 20 30 sigma=0\n"
                            "check k - - 50\n"
                            "imu 1001 - 1 2 sigma=0.01,-,0.02\n");
  CHECK(block.points[1].observed == std::array{false, false, true});
  CHECK(block.points[2].observed == std::array{true, true, false});
  CHECK(block.points[2].sigma_m.x() == exactly(0.01));
  CHECK(block.points[3].observed == std::array{true, true, false});
  CHECK(block.points[4].sigma_m == Eigen::Vector3d::Zero());  // sigma 0: held fixed
  CHECK(block.points[5].observed == std::array{false, false, true});
  CHECK(block.imu[0].observed == std::array{false, false, true});
  CHECK(block.imu[0].sigma_rad.z() == exactly(0.02 * kDeg));
  CHECK_THAT(error_of(kPrelude + "imu 1001 - 1 2 sigma=-\n"),
             Catch::Contains("test.adj:5: imu observes no angle"));
}

TEST_CASE("not observed: '-' in gps coordinates and sigmas") {
  const Block block = parse(kPrelude +
                            "photo 1002 mount=m1 t=1\n"
                            "photo 1003 mount=m1 t=2\n"
                            "gps 1001 - - 1000.5\n"
                            "gps 1002 10 20 30 sigma=0.02,0.02,-\n"
                            "gps 1003 10 - 30 sigma=0.03,-,0.05\n");
  REQUIRE(block.gps.size() == 3);
  CHECK(block.gps[0].observed == std::array{false, false, true});
  CHECK(block.gps[0].position_m.z() == exactly(1000.5));
  CHECK(block.gps[0].sigma_m.z() < 0);  // no sigma=: the group default applies
  CHECK(block.gps[1].observed == std::array{true, true, false});
  CHECK(block.gps[1].sigma_m.y() == exactly(0.02));
  CHECK(block.gps[2].observed == std::array{true, false, true});
  CHECK(block.gps[2].sigma_m.x() == exactly(0.03));
  CHECK(block.gps[2].sigma_m.z() == exactly(0.05));
  CHECK_THAT(error_of(kPrelude + "gps 1001 - - -\n"),
             Catch::Contains("test.adj:5: gps observes no coordinate"));
  CHECK_THAT(error_of(kPrelude + "gps 1001 1 2 - sigma=-,-,0.1\n"),
             Catch::Contains("test.adj:5: gps observes no coordinate"));
  CHECK_THAT(error_of(kPrelude + "gps 1001 1 2 3 sigma=-\n"),
             Catch::Contains("test.adj:5: gps observes no coordinate"));
}

TEST_CASE("quoted strings, comments, blanks, CRLF and a byte order mark") {
  const Block block = parse(
      "\xEF\xBB\xBF# comment line\r\n"
      "\r\n"
      "   title   \"Bloc de Montserrat: vol #3\"   # trailing comment\r\n"
      "camera \"rmk\" c=\"153\"\r\n"
      "mount m1 camera=rmk#comment glued to a token\r\n"
      "\t\tphoto 1001\tt=5 # tabs\r\n");
  CHECK(block.title == "Bloc de Montserrat: vol #3");
  CHECK(block.cameras[0].id == "rmk");
  CHECK(block.cameras[0].c == exactly(0.153));
  CHECK(block.mounts[0].id == "m1");
  CHECK(block.photos[0].t_s == exactly(5.0));
  CHECK(block.photos[0].where.line == 6);
  CHECK(parse("title \"\"\npoint p\n").title.empty());
  CHECK(parse("title Simple\n").title == "Simple");
  CHECK(parse("title \"Plaça d'Espanya\"\n").title == "Plaça d'Espanya");
}

TEST_CASE("includes: relative to the including file, nested, in any order") {
  const auto read = files({{"sub/a.adj", "include b.adj\nimage 1001 p1 1 2\n"},
                           {"sub/b.adj", "include ../c.adj\npoint p1\n"},
                           {"c.adj", "photo 1001 mount=m1\n"}});
  const Block block = parse_project_text(
      "include sub/a.adj\ncamera rmk c=150\nmount m1 camera=rmk\n", "main.adj", read);
  REQUIRE(block.images.size() == 1);
  CHECK(block.images[0].photo == 0);
  CHECK(block.photos[0].where.file == "c.adj");
  CHECK(block.points[0].where.file == "sub/b.adj");
  CHECK(block.points[0].where.line == 2);
  CHECK_THAT(error_of("include sub/a.adj\n"),
             Catch::Contains("include is not available") && Catch::Contains("test.adj:1:"));
  CHECK_THAT(error_of("include x.adj\n",
                      files({{"x.adj", "include y.adj\n"}, {"y.adj", "include x.adj\n"}})),
             Catch::StartsWith("y.adj:1: include cycle: test.adj -> x.adj -> y.adj -> x.adj"));
}

TEST_CASE("estimate: names as written, sigma in the parameter's unit, groups per member") {
  const Block block = parse(
      "units angle=deg image=um\n"
      "estimate photo.1001 sigma.photo.1001=1,1,2m,10,10,20arcsec camera.rmk.k1 "
      "sigma.camera.rmk.k1=1e-12\n"
      "estimate gps_drift.s1.velocity sigma.gps_drift.s1.velocity=1cm/s "
      "imu_drift.block.rate.heading "
      "sigma.imu_drift.block.rate.heading=0.001 mount.m1.sync sigma.mount.m1.sync=0.001s\n"
      "estimate point.p.7.Z sigma.point.p.7.Z=5cm datum.rotation.x sigma.datum.rotation.x=1mrad\n");
  std::map<std::string, double> sigma;
  for (const auto& request : block.estimates) sigma[request.name] = request.sigma.value_or(-1);
  REQUIRE(block.estimates.size() == 14);
  CHECK(sigma["photo.1001.X"] == exactly(1.0));
  CHECK(sigma["photo.1001.Z"] == exactly(2.0));
  CHECK(sigma["photo.1001.omega"] == exactly(10 * std::numbers::pi / 648000));
  CHECK(sigma["camera.rmk.k1"] == exactly(1.0));  // 1e-12 um^-2 = 1 m^-2
  CHECK(sigma["gps_drift.s1.velocity.y"] == exactly(0.01));
  CHECK(sigma["imu_drift.block.rate.heading"] == exactly(0.001 * kDeg));
  CHECK(sigma["mount.m1.sync"] == exactly(0.001));
  CHECK(sigma["point.p.7.Z"] == exactly(0.05));
  CHECK(sigma["datum.rotation.x"] == exactly(1e-3));
  CHECK(block.estimates[0].where.line == 2);
  // Without sigma any name passes through: the problem builder resolves it.
  CHECK(parse("estimate anything.at.all\n").estimates[0].name == "anything.at.all");
  CHECK_THAT(error_of("estimate camera.rmk sigma.camera.rmk=1\n"),
             Catch::Contains("unknown parameter name") && Catch::Contains("'camera.rmk'"));
}

TEST_CASE("references: a photo without mount= takes the only mount; photos without strip") {
  const Block block = parse("photo 1\ncamera c c=100\nmount only camera=c\n");
  CHECK(block.photos[0].mount == 0);
  CHECK(block.photos[0].strip == -1);
}

TEST_CASE("Ebner calibration keys") {
  const Block block = parse("camera e c=100 calibration=ebner base=30 b1=0.001 b12=-0.002\n");
  const auto& camera = block.cameras[0];
  CHECK(camera.calibration == alidade::models::CalibrationModel::ebner);
  CHECK(camera.ebner_base == exactly(0.03));
  CHECK(camera.ebner[0] == exactly(1e-6));
  CHECK(camera.ebner[11] == exactly(-2e-6));
  CHECK_THAT(error_of("camera e c=100 b1=0.001\n"), Catch::Contains("calibration=ebner"));
}

TEST_CASE("frames") {
  CHECK(parse("frame geocentric\n").frame.kind == alidade::models::FrameKind::geocentric);
  const Block south = parse("frame utm 33S\n");
  CHECK(south.frame.utm_zone == 33);
  CHECK_FALSE(south.frame.northern);
  CHECK_THAT(error_of("frame mercator\n"), Catch::Contains("(got 'mercator')"));
  CHECK_THAT(error_of("frame local 1 2\n"), Catch::Contains("expected local LAT LON H"));
}

TEST_CASE("malformed corpus: each project fails at the stated file:line naming the token") {
  const fs::path dir = kTestDir / "malformed";
  int count = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".adj") continue;
    ++count;
    std::ifstream in(entry.path());
    std::string first;
    std::getline(in, first);
    const std::string tag = "# expect: ";
    INFO(entry.path().filename().string());
    REQUIRE(first.starts_with(tag));
    const std::string expectation = first.substr(tag.size());
    const std::size_t colon = expectation.find(':');
    const std::size_t second = expectation.find(':', colon + 1);
    const std::string file = (dir / expectation.substr(0, colon)).lexically_normal().string();
    const std::string line = expectation.substr(colon + 1, second - colon - 1);
    const std::string text = expectation.substr(second + 2);
    const std::string message = error_of_file(entry.path());
    INFO(message);
    CHECK_THAT(message, Catch::StartsWith(file + ":" + line + ": ") && Catch::Contains(text));
  }
  CHECK(count >= 30);
}

TEST_CASE("malformed at run time: empty file, binary garbage, a line of 10^6 characters") {
  const TemporaryDirectory temporary;
  const fs::path empty = temporary.write("empty.adj", "");
  CHECK_THAT(error_of_file(empty), Catch::StartsWith(empty.string() + ":1: empty project"));

  std::string garbage = "camera rmk c=150\n";
  std::mt19937 random(7);
  for (int i = 0; i < 4096; ++i) garbage += static_cast<char>(random() % 256);
  const fs::path binary = temporary.write("binary.adj", garbage);
  const std::string message = error_of_file(binary);
  CHECK_THAT(message, Catch::StartsWith(binary.string() + ":"));
  CHECK_THAT(message, Catch::Contains("\\x") || Catch::Contains("unknown record"));

  const fs::path nul = temporary.write("nul.adj", std::string("point p1\npoint p2\0\n", 19));
  CHECK_THAT(error_of_file(nul), Catch::StartsWith(nul.string() + ":2: control character") &&
                                     Catch::Contains("(got '\\x00')"));
  const fs::path latin1 = temporary.write("latin1.adj", "title \"Pla\xE7\x61\"\n");
  CHECK_THAT(error_of_file(latin1), Catch::StartsWith(latin1.string() + ":1: malformed UTF-8") &&
                                        Catch::Contains("\\xE7"));

  const std::string long_id(1'000'000, 'x');
  const fs::path long_line =
      temporary.write("long.adj", "point p1\nimage 1001 " + long_id + " 1 2\n");
  CHECK_THAT(error_of_file(long_line),
             Catch::StartsWith(long_line.string() + ":2: undeclared photo") &&
                 Catch::Contains("(got '1001')"));
  const fs::path long_record = temporary.write("long_record.adj", long_id + "\n");
  CHECK_THAT(error_of_file(long_record),
             Catch::StartsWith(long_record.string() + ":1: unknown record") &&
                 Catch::Contains("(got 'xxxxxxxx"));
  const fs::path long_number =
      temporary.write("long_number.adj", "point p " + std::string(1'000'000, '9') + " 0 0\n");
  CHECK_THAT(error_of_file(long_number),
             Catch::StartsWith(long_number.string() + ":1: number out of range"));

  CHECK_THAT(error_of_file(temporary.path / "missing.adj"),
             Catch::StartsWith("cannot read project file") && Catch::Contains("missing.adj"));
  CHECK_THAT(error_of_file(temporary.path), Catch::StartsWith("cannot read project file"));
}

TEST_CASE("robustness: random edits of a valid project throw only InputError") {
  const std::string valid =
      "title \"t\"\nframe utm 31N\nunits image=um\ncamera rmk c=153000 k1=1e-12\n"
      "mount m1 camera=rmk lever=0,0,1 boresight=0:00:10,0,0\nstrip s t0=first\n"
      "photo 1001 mount=m1 strip=s t=1 eo=1,2,3,0,0,0\npoint p1 1 2 3\ncontrol c 1 2 - sigma=1cm\n"
      "image 1001 p1 1 2 sigma=3\ngps 1001 1 2 3\nimu 1001 1 2 -0:04:25.57\n"
      "estimate mount.m1.lever sigma.mount.m1.lever=0.1\nadjust vce=on\n";
  REQUIRE_NOTHROW(parse(valid));
  const std::string alphabet = " \t\n#\"=,:-.+0123456789eEmsdgx\x80\xC3\xA9";
  std::mt19937 random(2026);
  int failures = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::string text = valid;
    const int edits = 1 + static_cast<int>(random() % 4);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = random() % text.size();
      switch (random() % 3) {
        case 0:
          text.erase(at, 1 + random() % 8);
          break;
        case 1:
          text.insert(at, 1, alphabet[random() % alphabet.size()]);
          break;
        default:
          text[at] = alphabet[random() % alphabet.size()];
          break;
      }
    }
    try {
      parse(text);
    } catch (const InputError& error) {
      ++failures;
      CHECK_THAT(error.what(), Catch::StartsWith("test.adj:"));
    }
  }
  CHECK(failures > 1000);
}
