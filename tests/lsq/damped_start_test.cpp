// lsq::SolverOptions::start_lambda and function_tolerance (lsq/solver.hpp):
// a damped first step, damping kept as a trust region keeps it, and the
// relative-cost rule ending the iteration on a damped step, on a one-unknown
// problem whose minimum is known in closed form: observations a^3 = 8 and
// a^3 = 9 (sigma 1), minimised at a^3 = 8.5 with v^T P v = 2 * 0.5^2 = 0.5.
#include "alidade/lsq/adjustment.hpp"
#include "lsq/cube_model.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

using namespace alidade;

namespace {

lsq::Problem inconsistent_cube_problem(double start) {
  return testing::cube_problem(start, {8.0, 9.0});
}

}  // namespace

TEST_CASE("adjustment: a damped start under the relative-cost rule stops damped at the minimum",
          "[lsq][adjustment]") {
  lsq::Problem problem = inconsistent_cube_problem(1.5);
  lsq::SolverOptions options;
  options.start_lambda = 1e-4;
  options.function_tolerance = 1e-6;
  options.max_iterations = 100;
  const lsq::SolverSummary summary = lsq::solve(problem, options);
  REQUIRE(summary.converged());
  CHECK(summary.log.front().lambda == 1e-4);
  for (const auto& info : summary.log) CHECK(info.lambda > 0);  // never switched off
  // The rule stopped on a step that lowered v^T P v by less than 1e-6 of
  // it: the minimum 0.5 is then reached to well within 1e-5 relative (the
  // decrease falls geometrically, by at least a factor 2 per step here).
  CHECK(summary.final_vtpv >= 0.5 * (1 - 1e-12));
  CHECK(summary.final_vtpv <= 0.5 * (1 + 1e-5));
  // v^T P v - 0.5 = 2 (a^3 - 8.5)^2 <= 5e-6 bounds |a^3 - 8.5| by 1.6e-3,
  // |a - 8.5^(1/3)| by 1.6e-3 / (3 a^2) = 1.3e-4.
  CHECK(std::abs(problem.values(0)[0] - std::cbrt(8.5)) <= 1.3e-4);
}

TEST_CASE("adjustment: without the relative-cost rule a damped start drops its damping",
          "[lsq][adjustment]") {
  lsq::Problem problem = inconsistent_cube_problem(1.5);
  lsq::SolverOptions options;
  options.start_lambda = 1e-4;
  options.max_iterations = 100;
  const lsq::SolverSummary summary = lsq::solve(problem, options);
  REQUIRE(summary.converged());
  CHECK(summary.log.front().lambda == 1e-4);
  CHECK(summary.log.back().lambda == 0);  // the sigma rule is judged on an undamped step
  // The correction rule leaves a within 1e-4 of its sigma (sigma0 0.71 over
  // sqrt(N) = sqrt(2 (3 a^2)^2) = 17.7: sigma_a = 0.04), i.e. within 4e-6.
  CHECK(std::abs(problem.values(0)[0] - std::cbrt(8.5)) <= 4e-6);
}

TEST_CASE("adjustment: a negative start_lambda or function_tolerance is an invalid option",
          "[lsq][adjustment]") {
  lsq::Problem problem = inconsistent_cube_problem(1.5);
  lsq::SolverOptions options;
  options.start_lambda = -1;
  CHECK_THAT(lsq::solve(problem, options).message,
             Catch::Contains("start_lambda must not be negative"));
  options.start_lambda = 0;
  options.function_tolerance = -1e-6;
  CHECK_THAT(lsq::solve(problem, options).message,
             Catch::Contains("function_tolerance must not be negative"));
}
