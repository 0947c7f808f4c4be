// Tests of lsq/procedures/assessed_adjustment and solve_history on the
// pinhole bundle: a converged solve is assessed (its redundancy numbers sum
// to the redundancy, its group holds every component), one that does
// not converge is not, and the history of several solves joins them.
#include "alidade/lsq/procedures/assessed_adjustment.hpp"
#include "alidade/lsq/procedures/solve_history.hpp"
#include "lsq/pinhole_bundle.hpp"

#include <catch2/catch.hpp>

#include <stdexcept>

using namespace alidade;
using namespace alidade::lsq;
using alidade::testing::make_pinhole_bundle;

TEST_CASE("a converged solve is assessed: the redundancy numbers sum to the redundancy",
          "[lsq][procedures]") {
  auto bundle = make_pinhole_bundle({});
  AssessedAdjustment adjustment(bundle.problem, {}, {});
  const SolverSummary summary = adjustment.solve();
  REQUIRE(summary.converged());
  REQUIRE(adjustment.assessed());
  const Quality& quality = adjustment.quality();
  // sum r_i = n - u, the redundancy of the Gauss-Markov model (to rounding).
  CHECK(quality.reliability.total_redundancy() ==
        Approx(static_cast<double>(summary.redundancy)).epsilon(1e-9));
  REQUIRE(quality.groups.size() == 1);
  CHECK(quality.groups[0].count == 2 * bundle.problem.observation_count());  // (u, v) each
}

TEST_CASE("a solve that does not converge is not assessed, a later converged one is",
          "[lsq][procedures]") {
  auto bundle = make_pinhole_bundle({});
  SolverOptions options;
  options.max_iterations = 1;  // from perturbed values: not converged after one step
  {
    AssessedAdjustment adjustment(bundle.problem, options, {});
    const SolverSummary summary = adjustment.solve();
    CHECK(summary.termination == Termination::no_convergence);
    CHECK_FALSE(adjustment.assessed());
    CHECK_THROWS_AS(adjustment.quality(), std::logic_error);
  }
  AssessedAdjustment adjustment(bundle.problem, {}, {});
  CHECK(adjustment.solve().converged());
  CHECK(adjustment.assessed());
}

TEST_CASE(
    "a solve history adds iterations and seconds, joins the logs and keeps the latest "
    "termination",
    "[lsq][procedures]") {
  SolverSummary first, second;
  first.termination = Termination::converged;
  first.iterations = 3;
  first.log.resize(3);
  first.initial_vtpv = 100;
  first.final_vtpv = 10;
  first.seconds = 1;
  second.termination = Termination::no_convergence;
  second.message = "second";
  second.iterations = 2;
  second.log.resize(2);
  second.log.back().iteration = 2;
  second.initial_vtpv = 10;
  second.final_vtpv = 9;
  second.seconds = 0.5;

  SolveHistory later;
  later.append(second);
  SolveHistory history;
  history.append(SolveHistory{});  // nothing to join
  CHECK(history.solves == 0);
  history.append(first);
  history.append(later);
  CHECK(history.solves == 2);
  CHECK(history.summary.iterations == 5);
  CHECK(history.summary.log.size() == 5);
  CHECK(history.summary.log.back().iteration == 2);
  CHECK(history.summary.initial_vtpv == 100);
  CHECK(history.summary.final_vtpv == 9);
  CHECK(history.summary.seconds == 1.5);
  CHECK(history.summary.termination == Termination::no_convergence);
  CHECK(history.summary.message == "second");
}
