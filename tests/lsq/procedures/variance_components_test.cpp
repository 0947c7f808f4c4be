// Tests of lsq/procedures/variance_components on the pinhole bundle whose
// second strip is observed with 3 times the noise its a priori sigma says:
// the estimated factors recover the true variance ratios 1 and 9 within
// their sampling error, the settled flag against the estimates of the
// latest solve, and the round limit.
#include "alidade/lsq/procedures/variance_components.hpp"
#include "lsq/procedures/rebuilt_bundle.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace alidade;
using namespace alidade::lsq;
using alidade::testing::make_pinhole_bundle;
using alidade::testing::observed;
using alidade::testing::PinholeBundleSpec;

namespace {

// Group 0: the first strip's observations, simulated with the a priori
// sigma. Group 1: the second strip's, simulated with 3 times that sigma (the
// same random draws scaled: the simulator draws the same numbers for either
// sigma), so that the true factors are 1 and 9.
Problem two_strip_problem() {
  PinholeBundleSpec spec;
  const auto precise = make_pinhole_bundle(spec);
  spec.image_sigma *= 3;
  const auto noisy = make_pinhole_bundle(spec);
  const auto strip = [&](ObservationId i) {
    const BlockId camera = precise.problem.observation_blocks(i)[0];
    return static_cast<GroupId>((camera - precise.cameras.front()) / spec.cameras_per_strip);
  };
  return testing::rebuild(
      precise.problem, {"strip 0", "strip 1"},
      [&](ObservationId i) { return observed(strip(i) == 0 ? precise.problem : noisy.problem, i); },
      strip);
}

}  // namespace

TEST_CASE("variance components recover a group variance 9 times its a priori value",
          "[lsq][procedures][vce]") {
  Problem problem = two_strip_problem();
  AssessedAdjustment adjustment(problem, {}, {});
  REQUIRE(adjustment.solve().converged());
  const VarianceComponents vce = estimate_variance_components(adjustment, {});
  REQUIRE(adjustment.assessed());
  CHECK(vce.settled);
  CHECK(vce.rounds < 10);
  CHECK(vce.solves.solves == vce.rounds);

  const auto& groups = adjustment.quality().groups;
  REQUIRE(groups.size() == 2);
  const double truth[2] = {1, 9};
  for (GroupId g = 0; g < 2; ++g) {
    INFO("group " << g << " redundancy " << groups[g].redundancy);
    REQUIRE(groups[g].redundancy > 50);
    // A variance estimated from r degrees of freedom has the relative
    // sampling sigma sqrt(2 / r): within 3 of them (0.2 to 0.3 here).
    const double sampling = std::sqrt(2 / groups[g].redundancy);
    CHECK(std::abs(problem.variance_factor(g) / truth[g] - 1) < 3 * sampling);
  }
  // Settled: the estimate of the latest solve, which is the factor in use,
  // differs from the factor of that solve by less than 1 %.
  double largest = 0;
  for (GroupId g = 0; g < 2; ++g) {
    CHECK(problem.variance_factor(g) == groups[g].estimated_factor);
    largest =
        std::max(largest, std::abs(groups[g].estimated_factor / groups[g].variance_factor - 1));
  }
  CHECK(largest == vce.largest_change);
  CHECK(largest < 0.01);
}

TEST_CASE("variance components stop at the round limit and report it as not settled",
          "[lsq][procedures][vce]") {
  Problem problem = two_strip_problem();
  AssessedAdjustment adjustment(problem, {}, {});
  REQUIRE(adjustment.solve().converged());
  VarianceComponentOptions options;
  options.max_rounds = 1;
  const VarianceComponents vce = estimate_variance_components(adjustment, options);
  REQUIRE(adjustment.assessed());
  CHECK(vce.rounds == 1);
  CHECK(vce.solves.solves == 1);
  CHECK_FALSE(vce.settled);
  // The first estimate moved the second strip's factor from 1 to about 9.
  CHECK(vce.largest_change > 1);
  // The factors in use are those of the one re-solve.
  const auto& groups = adjustment.quality().groups;
  for (GroupId g = 0; g < 2; ++g) CHECK(problem.variance_factor(g) == groups[g].variance_factor);
}
