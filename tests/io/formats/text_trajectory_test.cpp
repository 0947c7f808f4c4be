// The text trajectory reader (io/formats/text_trajectory.hpp): a file
// written by hand read value by value in SI units, optional columns, and
// malformed files naming their line.
#include "alidade/io/formats/text_trajectory.hpp"

#include "alidade/models/input_error.hpp"

#include <catch2/catch.hpp>

#include <numbers>

using namespace alidade;

namespace {

constexpr double kDeg = std::numbers::pi / 180;

std::string error_of(const std::string& text) {
  try {
    io::parse_text_trajectory(text, "flight.txt");
  } catch (const models::InputError& e) {
    return e.what();
  }
  return "no error";
}

const std::string kHeader =
    "columns time[s] lat[deg] lon[deg] h[m] roll[deg] pitch[deg] heading[deg]\n";

}  // namespace

TEST_CASE("text trajectory: columns in any order, units converted", "[trajectory][text]") {
  const std::string text =
      "# exported trajectory\n"
      "columns time[s] heading[rad] lat[deg] lon[deg] h[m] roll[deg] pitch[deg] vn[m/s] "
      "ve[m/s] vd[m/s] sigma_n[cm] sigma_e[cm] sigma_d[cm] sigma_roll[arcsec] "
      "sigma_pitch[arcsec] sigma_heading[arcsec]\n"
      "\n"
      "100.000 1.5 41.5 2.0 1650.5 0.5 -1.0 0.1 60.0 -0.2 3 3 5 10 10 20\r\n"
      "100.005 1.5 41.5 2.0043 1650.6 0.5 -1.0 0.1 60.0 -0.2 3 3 5 10 10 20  # end\n";
  const models::EpochTrajectory t = io::parse_text_trajectory(text, "flight.txt");
  REQUIRE(t.size() == 2);
  const models::TrajectoryEpoch e = t.epoch(1);
  CHECK(e.t_s == 100.005);
  CHECK(std::abs(e.position.lat_rad - 41.5 * kDeg) < 1e-15);
  CHECK(std::abs(e.position.lon_rad - 2.0043 * kDeg) < 1e-15);
  CHECK(e.position.h_m == 1650.6);
  CHECK(std::abs(e.rph_rad.x() - 0.5 * kDeg) < 1e-15);
  CHECK(e.rph_rad.z() == 1.5);
  CHECK((*e.v_ned_m_s - Eigen::Vector3d(0.1, 60, -0.2)).norm() < 1e-15);
  CHECK((*e.sigma_ned_m - Eigen::Vector3d(0.03, 0.03, 0.05)).norm() < 1e-15);
  CHECK(std::abs(e.sigma_rph_rad->z() - 20 * kDeg / 3600) < 1e-18);
  CHECK(t.describe(1) == "line 5");
}

TEST_CASE("text trajectory: without velocities", "[trajectory][text]") {
  const models::EpochTrajectory t =
      io::parse_text_trajectory(kHeader + "1 41 2 100 0 0 90\n2 41 2 100 0 0 90\n", "f.txt");
  CHECK_FALSE(t.epoch(0).v_ned_m_s);
  CHECK_FALSE(t.epoch(0).sigma_ned_m);
}

TEST_CASE("text trajectory: malformed files name the line", "[trajectory][text]") {
  CHECK_THAT(error_of("1 41 2 100 0 0 90\n"),
             Catch::Contains("flight.txt:1:") && Catch::Contains("columns"));
  CHECK_THAT(error_of("columns time[s] lat[deg] lon[deg] h[m] roll[deg] pitch[deg] heading[deg] "
                      "speed[m/s]\n"),
             Catch::Contains("flight.txt:1:") && Catch::Contains("unknown trajectory column") &&
                 Catch::Contains("speed[m/s]"));
  CHECK_THAT(error_of("columns time[s] lat[km] lon[deg] h[m] roll[deg] pitch[deg] heading[deg]\n"),
             Catch::Contains("unknown or wrong unit"));
  CHECK_THAT(error_of("columns time[s] lat[deg] lon[deg] h[m] roll[deg] pitch[deg]\n"),
             Catch::Contains("lacks a required column") && Catch::Contains("heading"));
  CHECK_THAT(error_of(kHeader + "columns time[s] lat[deg] lon[deg] h[m] roll[deg] pitch[deg] "
                                "heading[deg] vn[m/s]\n"),
             Catch::Contains("flight.txt:2:"));
  CHECK_THAT(error_of("columns time[s] lat[deg] lon[deg] h[m] roll[deg] pitch[deg] heading[deg] "
                      "vn[m/s]\n"),
             Catch::Contains("all three columns"));
  CHECK_THAT(error_of(kHeader + "1 41 2 100 0 0 90\n2 41 2 nan 0 0 90\n"),
             Catch::Contains("flight.txt:3:") && Catch::Contains("'nan'"));
  CHECK_THAT(error_of(kHeader + "1 41 2 100 0 0 90\n2 41 2 100 0 0\n"),
             Catch::Contains("flight.txt:3:") && Catch::Contains("expected 7 values"));
  CHECK_THAT(error_of(kHeader + "2 41 2 100 0 0 90\n1 41 2 100 0 0 90\n"),
             Catch::Contains("flight.txt:3:") && Catch::Contains("out of order"));
  CHECK_THAT(error_of(kHeader + "2 41 2 100 0 0 90\n"), Catch::Contains("at least 2 epochs"));
  CHECK_THAT(error_of(kHeader + "1 95 2 100 0 0 90\n2 41 2 100 0 0 90\n"),
             Catch::Contains("flight.txt:2:") && Catch::Contains("latitude"));
}
