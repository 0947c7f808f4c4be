// Tests of lsq/procedures/robust_reweighting on the pinhole bundle with a
// planted gross error of 30 sigma on one image coordinate: the error ends
// with the floor weight (Danish) or k/t (Huber), the clean observations near
// 1, the estimates at those of the bundle without the erroneous observation;
// the settled flag against the weight function, the round limit, and the
// rejection of suspects and the return to the a priori weights.
#include "alidade/lsq/procedures/robust_reweighting.hpp"
#include "lsq/procedures/rebuilt_bundle.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace alidade;
using namespace alidade::lsq;
using alidade::testing::largest_difference_in_sigmas;
using alidade::testing::make_pinhole_bundle;
using alidade::testing::with_planted_error;

namespace {

constexpr double kImageSigma = 0.5;  // PinholeBundleSpec's default
constexpr double kErrorSigmas = 30;

// The simulated bundle, the same with the error planted in observation k, and
// the same without observation k (the error-free adjustment to compare with).
struct Blundered {
  Blundered()
      : bundle(make_pinhole_bundle({})),
        k(bundle.problem.observation_count() / 2),
        problem(with_planted_error(bundle.problem, k, 0, kErrorSigmas * kImageSigma)),
        without_k(with_planted_error(bundle.problem, k, 0, 0.0)) {
    without_k.set_active(k, false);
  }
  testing::PinholeBundle bundle;
  ObservationId k;
  Problem problem;
  Problem without_k;
};

// The largest change of weight that one more round would bring, from the
// quality of the latest solve: the definition of "settled".
double largest_pending_change(const AssessedAdjustment& adjustment,
                              const RobustReweighting& reweighting,
                              const RobustSettings& settings) {
  double largest = 0;
  for (ObservationId i = 0; i < adjustment.problem().observation_count(); ++i) {
    if (!adjustment.problem().observation(i).active) continue;
    const double t =
        standardised_residual(adjustment.quality().reliability, i, reweighting.weight[i]);
    largest = std::max(largest, std::abs(robust_weight(t, settings) - reweighting.weight[i]));
  }
  return largest;
}

}  // namespace

TEST_CASE("robust reweighting (Danish) floors a 30-sigma error and keeps the error-free estimates",
          "[lsq][procedures][robust]") {
  Blundered b;
  AssessedAdjustment reference(b.without_k, {}, {});
  REQUIRE(reference.solve().converged());
  AssessedAdjustment adjustment(b.problem, {}, {});
  REQUIRE(adjustment.solve().converged());
  // Without reweighting the error pulls the estimates off by more than a sigma.
  CHECK(largest_difference_in_sigmas(b.problem, b.without_k, reference.quality().covariance) > 1);

  const RobustReweighting robust = reweight_robustly(adjustment, {});
  REQUIRE(adjustment.assessed());
  CHECK(robust.settled);
  CHECK(robust.rounds < 30);
  CHECK(robust.solves.solves == robust.rounds);
  // t of the error is near 30 once it is down-weighted (r -> 1); the Danish
  // weight is below 4.1e-5 already at t = 10.
  CHECK(robust.test[b.k] > 10);
  CHECK(robust.weight[b.k] < 1e-4);
  // A clean component exceeds t = 3 (w < 1) with probability 0.0027 and
  // t = 3.9 (w < 0.5) with 1e-4: of about 250 clean observations a few at
  // most fall below 1, none below 0.5.
  int clean_downweighted = 0;
  // Changing the weight of an observation from 1 to w moves every estimate
  // by at most (1 - w) t_i sigmas; the floored weight of the error leaves
  // w_k t_k; the solves converge to 1e-4 sigma.
  double bound = robust.weight[b.k] * robust.test[b.k] + 1e-3;
  for (ObservationId i = 0; i < b.problem.observation_count(); ++i) {
    if (i == b.k) continue;
    CHECK(robust.weight[i] > 0.5);
    if (robust.weight[i] < 1) {
      ++clean_downweighted;
      bound += (1 - robust.weight[i]) * robust.test[i];
    }
  }
  CHECK(clean_downweighted <= 3);
  CHECK(largest_difference_in_sigmas(b.problem, b.without_k, reference.quality().covariance) <=
        bound);
}

TEST_CASE("robust reweighting (Huber) gives a 30-sigma error the weight k/t and settles truthfully",
          "[lsq][procedures][robust]") {
  Blundered b;
  AssessedAdjustment adjustment(b.problem, {}, {});
  REQUIRE(adjustment.solve().converged());
  RobustReweightingOptions options;
  options.weights.function = RobustFunction::huber;
  const RobustReweighting robust = reweight_robustly(adjustment, options);
  REQUIRE(adjustment.assessed());
  REQUIRE(robust.settled);
  // Settled: one more round would change no weight by 0.01 or more.
  CHECK(largest_pending_change(adjustment, robust, options.weights) == robust.largest_change);
  CHECK(robust.largest_change < options.settled_change);
  // Huber keeps the error's influence at k: its t stays above 15 (half of
  // it absorbed at most), so w = k / t < 0.1, within the settling change.
  CHECK(robust.test[b.k] > 15);
  CHECK(robust.weight[b.k] < 0.1);
  CHECK(std::abs(robust.weight[b.k] - options.weights.huber_k / robust.test[b.k]) <
        options.settled_change);
}

TEST_CASE("robust reweighting stops at the round limit and reports it as not settled",
          "[lsq][procedures][robust]") {
  RobustReweightingOptions options;
  options.weights.function = RobustFunction::huber;  // settles slowly on a large error
  int unlimited_rounds = 0;
  {
    Blundered b;
    AssessedAdjustment adjustment(b.problem, {}, {});
    REQUIRE(adjustment.solve().converged());
    unlimited_rounds = reweight_robustly(adjustment, options).rounds;
  }
  REQUIRE(unlimited_rounds > 2);

  Blundered b;
  AssessedAdjustment adjustment(b.problem, {}, {});
  const SolverSummary first = adjustment.solve();
  REQUIRE(first.converged());
  options.max_rounds = 2;
  const RobustReweighting robust = reweight_robustly(adjustment, options);
  CHECK(robust.rounds == 2);
  CHECK(robust.solves.solves == 2);
  CHECK_FALSE(robust.settled);
  CHECK(robust.largest_change >= options.settled_change);
  CHECK(largest_pending_change(adjustment, robust, options.weights) == robust.largest_change);

  // No round at all: the weights stay 1, the change they would make is reported.
  Blundered c;
  AssessedAdjustment unweighted(c.problem, {}, {});
  REQUIRE(unweighted.solve().converged());
  options.max_rounds = 0;
  const RobustReweighting none = reweight_robustly(unweighted, options);
  CHECK(none.rounds == 0);
  CHECK(none.solves.solves == 0);
  CHECK_FALSE(none.settled);
  CHECK(std::count(none.weight.begin(), none.weight.end(), 1.0) ==
        static_cast<long>(none.weight.size()));
  CHECK(none.largest_change == Approx(1 - options.weights.huber_k / none.test[c.k]));
}

TEST_CASE(
    "the suspects of a reweighting are rejected where allowed, then the a priori weights "
    "give the adjustment without them",
    "[lsq][procedures][robust]") {
  Blundered b;
  AssessedAdjustment reference(b.without_k, {}, {});
  REQUIRE(reference.solve().converged());
  AssessedAdjustment adjustment(b.problem, {}, {});
  REQUIRE(adjustment.solve().converged());
  RobustReweighting robust = reweight_robustly(adjustment, {});
  REQUIRE(adjustment.assessed());

  const auto downweighted = downweighted_observations(robust);
  REQUIRE_FALSE(downweighted.empty());
  CHECK(downweighted.front() == b.k);  // the lowest weight first
  for (size_t n = 1; n < downweighted.size(); ++n)
    CHECK(robust.weight[downweighted[n - 1]] <= robust.weight[downweighted[n]]);

  // Forbidden, the error stays active.
  RejectionRules forbid;
  forbid.may_reject = [&](ObservationId i) { return i != b.k; };
  for (const RejectedObservation& rejected : reject_suspects(adjustment, robust, forbid))
    CHECK(rejected.observation != b.k);
  REQUIRE(b.problem.observation(b.k).active);

  // Allowed, it is the first (largest t) rejection, round 0, w = t.
  int notified = 0;
  RejectionRules count;
  count.on_reject = [&](ObservationId i) {
    CHECK_FALSE(b.problem.observation(i).active);
    ++notified;
  };
  const auto rejected = reject_suspects(adjustment, robust, count);
  REQUIRE_FALSE(rejected.empty());
  CHECK(rejected.front().observation == b.k);
  CHECK(rejected.front().round == 0);
  CHECK(rejected.front().w == robust.test[b.k]);
  CHECK(rejected.front().critical == adjustment.settings().w_critical());
  CHECK(notified == static_cast<int>(rejected.size()));

  // With the weights back to 1 and only the error rejected, the solution is
  // the least-squares one without it (both converged to 1e-4 sigma).
  REQUIRE(rejected.size() == 1);
  CHECK(restore_a_priori_weights(adjustment, robust).converged());
  CHECK(adjustment.assessed());
  CHECK(std::count(robust.weight.begin(), robust.weight.end(), 1.0) ==
        static_cast<long>(robust.weight.size()));
  CHECK(largest_difference_in_sigmas(b.problem, b.without_k, reference.quality().covariance) <
        1e-3);
}
