// The `trajectory` and `events` records (io/project/records_trajectory.cpp,
// trajectory_attachment.cpp): photos of the mount get GPS (frame
// coordinates, checked against GeographicLib's LocalCartesian and
// Geocentric), IMU and velocity from the trajectory at their exposure time;
// own gps records win and the block notes it; events set the times; and the
// errors name the photo, its time and the span, or the file and line.
#include "alidade/io/project/project_parser.hpp"

#include "alidade/models/input_error.hpp"
#include "io/formats/scratch_directory.hpp"

#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/LocalCartesian.hpp>

#include <catch2/catch.hpp>

#include <fstream>
#include <numbers>

using namespace alidade;

namespace {

constexpr double kDeg = std::numbers::pi / 180;

// Three epochs 5 ms apart, then a gap of 1 s; at the origin of the local
// frame, flying east at 60 m/s.
const std::string kTrajectory =
    "columns time[s] lat[deg] lon[deg] h[m] roll[deg] pitch[deg] heading[deg] vn[m/s] ve[m/s] "
    "vd[m/s]\n"
    "100.000 41.5 2.0 1500.0 1.0 -2.0 89.0 0.5 60.0 -0.25\n"
    "100.005 41.5 2.0000036 1500.0 1.0 -2.0 89.0 0.5 60.0 -0.25\n"
    "100.010 41.5 2.0000072 1500.0 1.0 -2.0 89.0 0.5 60.0 -0.25\n"
    "101.010 41.5 2.0007272 1500.0 1.0 -2.0 89.0 0.5 60.0 -0.25\n";

const std::string kPrelude = "units angle=deg\ncamera c c=153\nmount m1 camera=c\n";

struct Project {
  testing::ScratchDirectory dir{"trajectory-project"};
  explicit Project(const std::string& text, const std::string& events = "") {
    std::ofstream(dir.path() / "flight.txt") << kTrajectory;
    if (!events.empty()) std::ofstream(dir.path() / "events.txt") << events;
    std::ofstream(dir.path() / "block.adj") << text;
  }
  models::Block parse() const { return io::parse_project(dir.path() / "block.adj"); }
  std::string error() const {
    try {
      parse();
    } catch (const models::InputError& e) {
      return e.what();
    }
    return "no error";
  }
};

}  // namespace

TEST_CASE("trajectory record: GPS, IMU and velocity at the exposure", "[trajectory][project]") {
  const Project project("frame local 41.5 2.0 0\n" + kPrelude +
                        "photo p1 t=100.005\n"
                        "trajectory flight.txt format=text sigma.gps=0.1m sigma.imu=0.01\n");
  const models::Block block = project.parse();
  REQUIRE(block.gps.size() == 1);
  REQUIRE(block.imu.size() == 1);
  double e = 0, n = 0, u = 0;
  GeographicLib::LocalCartesian(41.5, 2.0, 0).Forward(41.5, 2.0000036, 1500.0, e, n, u);
  CHECK((block.gps[0].position_m - Eigen::Vector3d(e, n, u)).norm() < 1e-6);
  CHECK(block.gps[0].sigma_m == Eigen::Vector3d::Constant(0.1));
  CHECK(block.gps[0].where.line == 6);
  CHECK((block.imu[0].rph_rad - Eigen::Vector3d(1, -2, 89) * kDeg).norm() < 1e-12);
  CHECK(std::abs(block.imu[0].sigma_rad.x() - 0.01 * kDeg) < 1e-15);
  // Local E N U at 0.3 m from the origin: (ve, vn, -vd), whose axes turn
  // by 0.3 m / 6.4e6 m = 5e-8 rad from the origin's: 3e-6 m/s at 60 m/s.
  REQUIRE(block.photos[0].velocity_m_s);
  CHECK((*block.photos[0].velocity_m_s - Eigen::Vector3d(60, 0.5, 0.25)).norm() < 1e-5);
  REQUIRE(block.notes.size() == 1);
  CHECK_THAT(block.notes[0], Catch::Contains("1 photos interpolated"));
}

TEST_CASE("trajectory record: time_offset shifts the exposure into trajectory time",
          "[trajectory][project]") {
  const Project shifted("frame local 41.5 2.0 0\n" + kPrelude +
                        "photo p1 t=99.0\n"
                        "trajectory flight.txt format=text time_offset=1.005s\n");
  const Project direct("frame local 41.5 2.0 0\n" + kPrelude +
                       "photo p1 t=100.005\ntrajectory flight.txt format=text\n");
  const models::Block a = shifted.parse(), b = direct.parse();
  CHECK(a.photos[0].t_s == 99.0);
  // 1e-9 m: the two times differ in their last bits only.
  CHECK((a.gps[0].position_m - b.gps[0].position_m).norm() < 1e-9);
}

TEST_CASE("trajectory record: geocentric coordinates, events, own records win",
          "[trajectory][project]") {
  const Project project("frame geocentric\n" + kPrelude +
                            "photo p1\nphoto p2 t=5\n"
                            "gps p2 1 2 3\n"
                            "trajectory flight.txt format=text\nevents events.txt\n",
                        "time_system gps\np1 100.0\np2 100.01\n");
  const models::Block block = project.parse();
  CHECK(block.photos[0].t_s == 100.0);
  CHECK(block.photos[1].t_s == 100.01);
  REQUIRE(block.gps.size() == 2);
  CHECK(block.gps[0].position_m == Eigen::Vector3d(1, 2, 3));  // p2's own record
  double x = 0, y = 0, z = 0;
  GeographicLib::Geocentric::WGS84().Forward(41.5, 2.0, 1500.0, x, y, z);
  CHECK((block.gps[1].position_m - Eigen::Vector3d(x, y, z)).norm() < 1e-6);
  CHECK(block.gps[1].sigma_m == Eigen::Vector3d::Constant(-1));  // the group default
  CHECK(block.imu.size() == 2);
  CHECK_THAT(block.notes[0], Catch::Contains("own records win for 1 gps and 0 imu"));
}

TEST_CASE("trajectory record: errors name the photo, its time and the span, or the file",
          "[trajectory][project]") {
  const std::string frame = "frame local 41.5 2.0 0\n" + kPrelude;
  const std::string record = "trajectory flight.txt format=text\n";
  CHECK_THAT(Project(frame + "photo p1 t=99.9\n" + record).error(),
             Catch::Contains("block.adj:5:") && Catch::Contains("photo p1") &&
                 Catch::Contains("99.9") && Catch::Contains("before the span") &&
                 Catch::Contains("100.000000 .. 101.010000 s"));
  CHECK_THAT(Project(frame + "photo p1 t=101.5\n" + record).error(),
             Catch::Contains("after the span"));
  CHECK_THAT(
      Project(frame + "photo p1 t=100.5\n" + record).error(),
      Catch::Contains("gap between line 4 and line 5") && Catch::Contains("max_gap=0.100000"));
  CHECK(
      Project(frame + "photo p1 t=100.5\ntrajectory flight.txt format=text max_gap=2\n").error() ==
      "no error");
  CHECK_THAT(
      Project(frame + "photo p1 t=100\ntrajectory flight.txt format=text mount=m9\n").error(),
      Catch::Contains("block.adj:6:") && Catch::Contains("undeclared mount"));
  CHECK_THAT(Project(frame + "photo p1 t=100\ntrajectory none.txt format=text\n").error(),
             Catch::Contains("block.adj:6:") && Catch::Contains("none.txt") &&
                 Catch::Contains("cannot read"));
  CHECK_THAT(Project(frame + "photo p1 t=100\ntrajectory flight.txt format=xyz\n").error(),
             Catch::Contains("unknown format"));
  CHECK_THAT(Project(frame + "photo p1 t=100\ntrajectory flight.txt\n").error(),
             Catch::Contains("missing key format="));
  CHECK_THAT(Project(frame + "photo p1 t=100\ntrajectory flight.txt format=sbet\n").error(),
             Catch::Contains("block.adj:6:") && Catch::Contains("flight.txt") &&
                 Catch::Contains("whole number"));
  CHECK_THAT(Project(frame + "photo p1 t=100\n" + record + record).error(),
             Catch::Contains("block.adj:7:") && Catch::Contains("second trajectory"));
  CHECK_THAT(
      Project(frame + "photo p1\n" + record + "events events.txt\n", "time_system gps\np7 100\n")
          .error(),
      Catch::Contains("block.adj:7:") && Catch::Contains("events.txt:2:") &&
          Catch::Contains("undeclared photo"));
}

TEST_CASE("trajectory record: per-epoch sigmas of a text trajectory", "[trajectory][project]") {
  testing::ScratchDirectory dir("trajectory-sigmas");
  std::ofstream(dir.path() / "flight.txt")
      << "columns time[s] lat[deg] lon[deg] h[m] roll[deg] pitch[deg] heading[deg] sigma_n[cm] "
         "sigma_e[cm] sigma_d[cm] sigma_roll[arcsec] sigma_pitch[arcsec] sigma_heading[arcsec]\n"
         "10.0 41.5 2.0 1500 0 0 0 2 3 6 10 10 30\n"
         "10.1 41.5 2.0 1500 0 0 0 4 3 6 10 10 50\n";
  std::ofstream(dir.path() / "block.adj")
      << "frame local 41.5 2.0 0\n"
      << kPrelude << "photo p1 t=10.05\ntrajectory flight.txt format=text\n";
  const models::Block block = io::parse_project(dir.path() / "block.adj");
  REQUIRE(block.gps.size() == 1);
  REQUIRE(block.gps[0].covariance_m2);
  // Halfway: sigma_n 3 cm, sigma_e 3 cm, sigma_d 6 cm; above the origin the
  // local frame's E N U are the epoch's E N -D, so C = diag(9, 9, 36) cm^2
  // up to the central difference of the frame map over +-1 cm, whose
  // coordinates round at 1e-9 m: up to 1e-6 relative, 4e-9 m^2 here
  // (6e-10 m^2 measured).
  const Eigen::Matrix3d expected = Eigen::Vector3d(9e-4, 9e-4, 36e-4).asDiagonal();
  CHECK((*block.gps[0].covariance_m2 - expected).norm() < 4e-9);
  const double arcsec = kDeg / 3600;
  CHECK((block.imu[0].sigma_rad - Eigen::Vector3d(10, 10, 40) * arcsec).norm() < 1e-15);
}
