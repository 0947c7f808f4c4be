// Tests of io/report/report_text: every section of report.txt from a hand-built result.
#include "io/report/report_text.hpp"

#include "io/report/hand_built_result.hpp"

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
       {"Project summary", "Iterations", "Sigma0 and global test", "Variance components",
        "RMS of residuals", "Auxiliary parameters", "Camera calibration", "Hypothesis tests",
        "Check points: given - intersected", "Correlations |rho| >= 0.9 among auxiliary parameters",
        "Data snooping", "Largest residuals (top 20 by |w|)", "Convergence"}) {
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
