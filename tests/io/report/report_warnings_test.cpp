// Tests of the report sections "Warnings" (report_sections_warnings.cpp)
// and "Last state" (report_sections_last_state.cpp) on the hand-built
// result: the warnings stand above the project summary, the rejection count
// is compared with alpha's, and a result that was not solved shows its
// residuals normalised by their a priori sigma (worked out by hand from the
// hand-built values), per photo, and the remedy for each undetermined
// parameter.
#include "alidade/io/report/report_text.hpp"

#include "io/report/hand_built_result.hpp"

#include <catch2/catch.hpp>

#include <sstream>
#include <string>

using namespace alidade;

namespace {

std::string report_of(const models::AdjustmentResult& result) {
  std::ostringstream out;
  io::write_report(result, out);
  return out.str();
}

}  // namespace

TEST_CASE("report: warnings stand above the summary with the rejections alpha predicts") {
  models::AdjustmentResult r = test::hand_built_result();
  r.warnings = {{"group_rejections", "group imu lost 9 of its 10 observations (90 %)"}};
  r.rejection_check = {true, 458, 0.001, 0.458, 4, 10};
  const std::string report = report_of(r);
  const auto warnings =
      report.find("\nWarnings (1)\n============\n!!! group_rejections: group imu");
  REQUIRE(warnings != std::string::npos);
  CHECK(warnings < report.find("Project summary"));
  CHECK_THAT(report, Catch::Contains("Rejections: 10 observations rejected; alpha0 = 0.001 alone "
                                     "would reject about 0.5 of the 458 tested residual components "
                                     "(at most 4 with probability 99.9 %)."));
}

TEST_CASE("report: without warnings or snooping there is no Warnings section") {
  CHECK_THAT(report_of(test::hand_built_result()), !Catch::Contains("Warnings ("));
}

TEST_CASE("report: the last state of a failed adjustment shows v / sigma by kind and photo") {
  const std::string report = report_of(test::non_converged());
  REQUIRE_THAT(report, Catch::Contains("Last state: why the adjustment was not solved"));
  // IMU: heading residual of p5 95" over its sigma 10" is the largest, 9.5.
  CHECK_THAT(report, Catch::Contains("Largest residuals (top 20 by |v / sigma|)"));
  CHECK_THAT(
      report,
      Catch::Matches(
          "[\\s\\S]*by \\|v / sigma\\|\\):\nkind[^\n]*\nimu +p5 +- +heading +95 +9\\.5 [\\s\\S]*"));
  // Image of p3: x 12.5 um / 5 um = 2.5, y -1.5 / 5 = -0.3: RMS v/sigma sqrt((2.5^2 + 0.3^2) / 2)
  // = 1.78.
  CHECK_THAT(report, Catch::Matches("[\\s\\S]*\np3 +1 +12\\.5 +1\\.5 +1\\.78\n[\\s\\S]*"));
  // The w-test table needs a solution.
  CHECK_THAT(report, !Catch::Contains("by |w|)"));
}

TEST_CASE("report: a rank deficiency lists each undetermined parameter with its remedy") {
  models::AdjustmentResult r = test::non_converged();
  r.summary.termination = lsq::Termination::rank_deficient;
  r.summary.undetermined_parameters = {"point.t9", "datum.scale"};
  const std::string report = report_of(r);
  CHECK_THAT(report, Catch::Contains("Undetermined parameters and what to do:"));
  // The datum first; the point moves with it.
  CHECK_THAT(report, Catch::Contains("  datum (1): datum.scale\n      the datum transfer needs at "
                                     "least three control points"));
  CHECK_THAT(report, Catch::Contains("  point (1): point.t9\n      they move together with the "
                                     "parameters above"));
  r.summary.undetermined_parameters = {"point.t9", "point.t10"};
  CHECK_THAT(report_of(r), Catch::Contains("  point (2): point.t9, point.t10\n      measured in "
                                           "fewer than two photos"));
}
