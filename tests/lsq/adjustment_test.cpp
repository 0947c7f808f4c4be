// lsq::Adjustment: the errors it documents and the Levenberg-Marquardt
// fallback of its iteration, on problems whose solution is known exactly.
#include "alidade/lsq/adjustment.hpp"
#include "lsq/cube_model.hpp"
#include "lsq/pinhole_bundle.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

using namespace alidade;

namespace {

// Observations of a^3 = 8 with sigma 1: v^T P v is 0 at a = 2 exactly.
lsq::Problem cube_problem(double start, int observations) {
  return testing::cube_problem(start, std::vector<double>(observations, 8.0));
}

}  // namespace

TEST_CASE("adjustment with invalid options: solve reports them, covariance throws",
          "[lsq][adjustment]") {
  auto bundle = testing::make_pinhole_bundle({});
  lsq::SolverOptions options;
  options.max_iterations = 0;
  lsq::Adjustment adjustment(bundle.problem, options);
  const lsq::SolverSummary summary = adjustment.solve();
  CHECK(summary.termination == lsq::Termination::invalid_options);
  CHECK_THAT(summary.message, Catch::Contains("max_iterations must be at least 1"));
  // adjustment.hpp: std::runtime_error naming what is wrong with the options.
  CHECK_THROWS_AS(adjustment.covariance(), std::runtime_error);
  CHECK_THROWS_WITH(adjustment.covariance(), Catch::Contains("max_iterations must be at least 1"));
}

TEST_CASE("adjustment: after release_structure a covariance made before is kept and no solve runs",
          "[lsq][adjustment]") {
  auto bundle = testing::make_pinhole_bundle({});
  lsq::Adjustment adjustment(bundle.problem, lsq::SolverOptions{});
  REQUIRE(adjustment.solve().converged());
  const lsq::Covariance covariance = adjustment.covariance();
  const Eigen::MatrixXd before = covariance.cofactor(0, 0);
  adjustment.release_structure();
  // The covariance holds its own cofactors, not the released factor's.
  CHECK(covariance.cofactor(0, 0) == before);
  CHECK_THROWS_AS(adjustment.solve(), std::logic_error);
  CHECK_THROWS_AS(adjustment.covariance(), std::logic_error);
}

TEST_CASE("adjustment: an overshooting Gauss-Newton step is damped and a = 2 is reached",
          "[lsq][adjustment]") {
  lsq::Problem problem = cube_problem(0.01, 3);
  lsq::SolverOptions options;
  options.max_iterations = 100;
  const lsq::SolverSummary summary = lsq::Adjustment(problem, options).solve();
  REQUIRE(summary.converged());
  bool rejected = false, damped = false;
  for (const auto& info : summary.log) {
    rejected = rejected || !info.accepted;
    damped = damped || info.lambda > 0;
  }
  CHECK(rejected);
  CHECK(damped);
  CHECK(summary.log.back().lambda == 0);  // convergence is judged on an undamped step
  // The root of a^3 = 8: Newton's last steps leave rounding only (a few ulp of 2).
  CHECK(std::abs(problem.values(0)[0] - 2.0) <= 1e-14);
  CHECK(summary.final_vtpv <= 1e-24);
}

TEST_CASE("adjustment without Levenberg-Marquardt: the overshooting step ends the iteration",
          "[lsq][adjustment]") {
  lsq::Problem problem = cube_problem(0.01, 3);
  lsq::SolverOptions options;
  options.levenberg_marquardt = false;
  const lsq::SolverSummary summary = lsq::Adjustment(problem, options).solve();
  CHECK(summary.termination == lsq::Termination::no_convergence);
  CHECK_THAT(summary.message, Catch::Contains("Levenberg-Marquardt off"));
  CHECK(problem.values(0)[0] == 0.01);  // the rejected step leaves the values as they were
}

TEST_CASE("adjustment: fewer observations than unknowns stop before any iteration",
          "[lsq][adjustment]") {
  lsq::Problem problem = cube_problem(1.0, 0);
  const lsq::SolverSummary summary = lsq::Adjustment(problem, {}).solve();
  CHECK(summary.termination == lsq::Termination::rank_deficient);
  CHECK_THAT(summary.message, Catch::Contains("fewer observations (0) than unknowns (1)"));
  CHECK(summary.iterations == 0);
}
