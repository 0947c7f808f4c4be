// Tests of io/report/report_text: every section of report.txt from a hand-built result.
#include "alidade/io/report/report_text.hpp"

#include "io/report/hand_built_result.hpp"

#include <fmt/format.h>
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>
#include <string>

using namespace alidade;
using namespace alidade::io;

namespace {

std::string report_of(const models::AdjustmentResult& result) {
  std::ostringstream out;
  write_report(result, out);
  return out.str();
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST_CASE("report has every section heading") {
  const auto text = report_of(alidade::test::hand_built_result());
  for (const char* heading :
       {"Run", "Project summary", "Iterations", "Sigma0 and global test", "Variance components",
        "RMS of residuals", "Auxiliary parameters", "Camera calibration", "Hypothesis tests",
        "Check points: intersected - given", "Correlations |rho| >= 0.9 among auxiliary parameters",
        "Data snooping", "Largest residuals (top 20 by |w|)",
        "GPS and IMU residuals per photo, strip by strip", "Convergence"}) {
    INFO(heading);
    CHECK(has(text, std::string(heading) + "\n"));
  }
  CHECK_FALSE(has(text, "ADJUSTMENT FAILED"));
}

TEST_CASE("report shows the boresight in D M S with arc-second sigmas") {
  const auto text = report_of(alidade::test::hand_built_result());
  CHECK(has(text, "0° 4' 25.57\""));
  CHECK(has(text, "(2.12\")"));
  CHECK(has(text, "-0° 1' 52.35\""));
  CHECK(has(text, "(1.63\")"));
  CHECK(has(text, "180° 1' 14.64\""));
  CHECK(has(text, "Boresight misalignment"));
  CHECK(has(text, "0.0650 m"));     // lever arm in m
  CHECK(has(text, "0.0500\"/s"));   // heading drift rate per second
  CHECK(has(text, "153.0125 mm"));  // principal distance in mm
}

TEST_CASE("report gives t-values and the tests with their critical values") {
  const auto text = report_of(alidade::test::hand_built_result());
  CHECK(has(text, "5.42"));  // lever.x: 0.065 / 0.012
  CHECK(has(text, "t = 12.500, critical t = 3.300"));
  CHECK(has(text, "F = 2100000.000, critical F = 5.460"));
  CHECK(has(text, "heading drift rate of the block is zero"));
  CHECK(has(text, "Tested: H0 the parameter is zero"));
  CHECK(has(text, "Tested: H0 H x = w"));
}

TEST_CASE("report explains the global test") {
  const auto text = report_of(alidade::test::hand_built_result());
  CHECK(has(text, "[0.8670, 1.1500]"));
  CHECK(has(text, "passed"));
  CHECK(has(text, "alpha = 0.001"));
}

TEST_CASE("report gives RMS of residuals in natural units") {
  const auto text = report_of(alidade::test::hand_built_result());
  CHECK(has(text, "3.60 um"));
  CHECK(has(text, "3.70 um"));
  CHECK(has(text, "0.082 m"));
  CHECK(has(text, "27.40 arcsec"));
}

TEST_CASE("report labels the components of height-only GPS observations") {
  models::AdjustmentResult result = alidade::test::hand_built_result();
  for (auto& group : result.groups)
    if (group.name == "gps") group.rms = {std::nan(""), std::nan(""), 0.125};
  models::ObservationResult height;
  height.kind = alidade::models::ObservationKind::gps;
  height.photo = "p2";
  height.components = {2};
  height.residual = {0.375};
  height.sigma = {0.05};
  height.redundancy = {0.8};
  height.w = {9.5};  // the largest |w|: first in the list
  height.mdb = {0.23};
  result.observations.push_back(height);
  const auto text = report_of(result);
  const auto rms = text.find("RMS of residuals");
  REQUIRE(rms != std::string::npos);
  const auto line_start = text.find("\ngps ", rms);
  REQUIRE(line_start != std::string::npos);
  const std::string line =
      text.substr(line_start + 1, text.find('\n', line_start + 1) - line_start);
  CHECK(has(line, "X         -"));
  CHECK(has(line, "Y         -"));
  CHECK(has(line, "Z     0.125 m"));
  const auto largest = text.find("Largest residuals");
  REQUIRE(largest != std::string::npos);
  CHECK(has(text.substr(largest), "gps      p2           -                Z"));
}

TEST_CASE("report lists check points with their RMS, correlations, rejections, largest residuals") {
  const auto text = report_of(alidade::test::hand_built_result());
  CHECK(has(text, "not intersected: seen in one photo only"));
  CHECK(has(text, "RMS over 2 of 3 check points"));
  CHECK(has(text, "0.092"));  // RMS X: sqrt((0.12^2 + 0.05^2) / 2)
  CHECK(has(text, "0.9530"));
  CHECK(has(text, "-0.9120"));
  CHECK(has(text, "5.90"));  // rejected image observation's w
  // Largest |w| first: the heading residual of p5 (w = 6.8, 95").
  const auto largest = text.find("Largest residuals");
  REQUIRE(largest != std::string::npos);
  const auto p5 = text.find("imu      p5", largest);
  const auto p3 = text.find("image    p3", largest);
  REQUIRE(p5 != std::string::npos);
  REQUIRE(p3 != std::string::npos);
  CHECK(p5 < p3);
  CHECK(has(text.substr(largest), "95.000"));
  CHECK(has(text.substr(largest), "12.500"));  // image residual in um
}

TEST_CASE("report of a non-converged adjustment says why at the top") {
  const auto text = report_of(alidade::test::non_converged());
  const auto banner = text.find("ADJUSTMENT FAILED: no convergence");
  REQUIRE(banner != std::string::npos);
  CHECK(banner < text.find("Project summary"));
  CHECK(has(text, "20 iterations without convergence"));
  CHECK(has(text, "Not conclusive: the adjustment did not converge"));
}

TEST_CASE("report of a rank-deficient adjustment names the undetermined parameters") {
  auto result = alidade::test::non_converged();
  result.summary.termination = alidade::lsq::Termination::rank_deficient;
  result.summary.message = "the normal equations are singular";
  result.summary.undetermined_parameters = {"mount.m1.sync", "mount.m1.lever.x"};
  const auto text = report_of(result);
  CHECK(has(text, "ADJUSTMENT FAILED: rank deficient"));
  CHECK(has(text, "undetermined parameters: mount.m1.sync mount.m1.lever.x"));
}

TEST_CASE("report of an empty result still has its frame sections") {
  const auto text = report_of(models::AdjustmentResult{});
  CHECK(has(text, "Project summary"));
  CHECK(has(text, "Sigma0 and global test"));
  CHECK(has(text, "no observation rejected"));
}

TEST_CASE("report lists the flight data notes after the summary, and only when there are some") {
  auto result = alidade::test::hand_built_result();
  CHECK_FALSE(has(report_of(result), "Flight data\n"));
  result.block.notes.push_back(
      "trajectory flight.sbet (block.adj:12): GPS and IMU of 40 photos interpolated; their own "
      "records win for 2 gps and 0 imu");
  const auto text = report_of(result);
  const auto section = text.find("Flight data\n");
  REQUIRE(section != std::string::npos);
  CHECK(text.find("Project summary") < section);
  CHECK(section < text.find("Iterations"));
  CHECK(has(text, "their own records win for 2 gps and 0 imu\n"));
}

TEST_CASE("report folds fixed auxiliary parameters of one family and value into one line") {
  auto result = alidade::test::hand_built_result();
  for (const char* strip : {"s1", "s2"})
    for (const char* angle : {"roll", "pitch"})
      result.parameters.push_back({fmt::format("imu_drift.{}.rate.{}", strip, angle), 0, 0,
                                   models::ParameterState::fixed, true, 0});
  const auto text = report_of(result);
  CHECK(has(text,
            "4 imu_drift parameters fixed at 0.0000\"/s: imu_drift.*.rate.roll, "
            "imu_drift.*.rate.pitch\n"));
  CHECK_FALSE(has(text, "imu_drift.s1.rate.roll"));
  result.parameters.resize(result.parameters.size() - 2);  // two: listed one by one
  CHECK(has(report_of(result), "imu_drift.s1.rate.roll"));
}

TEST_CASE("report labels each solve of the iteration log and says converged once") {
  auto result = alidade::test::hand_built_result();
  result.rounds = {{"initial adjustment", 0, 1}, {"data snooping round 1", 1, 1}};
  const auto text = report_of(result);
  CHECK(has(text, "-- initial adjustment\n"));
  CHECK(has(text, "-- data snooping round 1\n"));
  CHECK(text.find("-- initial adjustment") < text.find("-- data snooping round 1"));
  CHECK(has(text, "in 2 solves"));
  CHECK(has(text, "Convergence\n===========\nconverged: corrections below 1e-4 sigma\n"));
  result.summary.message = "converged";  // lsq's message when it adds nothing
  CHECK(has(report_of(result), "Convergence\n===========\nconverged\n"));
}

TEST_CASE("report gives the IMU residuals per photo strip by strip in time order") {
  const auto text = report_of(alidade::test::hand_built_result());
  // Strip s1 is stored against time order (p1 at t = 100 s, p3 at 98 s).
  const auto s1 = text.find("\nstrip s1\n"), s2 = text.find("\nstrip s2\n");
  REQUIRE(s1 != std::string::npos);
  REQUIRE(s2 != std::string::npos);
  CHECK(text.find("\np3 ", s1) < text.find("\np1 ", s1));
  CHECK(text.find("\np1 ", s1) < s2);
  CHECK(text.find("\np4 ", s2) != std::string::npos);
  // p1: roll 3 (0 - 2) = -6", pitch -2 (0 - 3) = 6", heading 20 (0 - 2.5) = -50"
  // (hand_built_result).
  const auto row = text.find("\np1 ", s1) + 1;
  std::istringstream fields(text.substr(row, text.find('\n', row) - row));
  std::string id, roll, pitch, heading;
  fields >> id >> roll >> pitch >> heading;
  CHECK(roll == "-6.00");
  CHECK(pitch == "6.00");
  CHECK(heading == "-50.00");
}
