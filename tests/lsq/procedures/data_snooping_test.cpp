// Tests of lsq/procedures/data_snooping on the pinhole bundle with planted
// gross errors of 30 sigma on image coordinates: the erroneous observation
// is rejected first, with its gross error estimated within its sigma; the
// loop stops with no |w| above the critical value; what may_reject forbids
// is never rejected; the rejection limit stops the loop and says so.
#include "alidade/lsq/procedures/data_snooping.hpp"
#include "lsq/procedures/rebuilt_bundle.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace alidade;
using namespace alidade::lsq;
using alidade::testing::largest_difference_in_sigmas;
using alidade::testing::make_pinhole_bundle;
using alidade::testing::with_planted_error;

namespace {

constexpr double kImageSigma = 0.5;  // PinholeBundleSpec's default
constexpr double kError = 30 * kImageSigma;

// The largest |w| over the active observations `rules` allow to reject.
double largest_rejectable_w(const AssessedAdjustment& adjustment, const RejectionRules& rules) {
  const Problem& problem = adjustment.problem();
  const Reliability& r = adjustment.quality().reliability;
  double largest = 0;
  for (ObservationId i = 0; i < problem.observation_count(); ++i) {
    if (!problem.observation(i).active || !rules.allows(i)) continue;
    for (int c = 0; c < problem.residual_size(i); ++c)
      largest = std::max(largest, std::abs(r.w[r.first[i] + c]));
  }
  return largest;
}

}  // namespace

TEST_CASE(
    "data snooping rejects a planted 30-sigma error first and stops with no |w| above "
    "the critical value",
    "[lsq][procedures][snooping]") {
  auto bundle = make_pinhole_bundle({});
  const ObservationId k = bundle.problem.observation_count() / 2;
  Problem problem = with_planted_error(bundle.problem, k, 0, kError);
  Problem without_k = with_planted_error(bundle.problem, k, 0, 0.0);
  without_k.set_active(k, false);
  AssessedAdjustment reference(without_k, {}, {});
  REQUIRE(reference.solve().converged());
  AssessedAdjustment adjustment(problem, {}, {});
  REQUIRE(adjustment.solve().converged());

  // Before the rejection the estimated gross error -v/r of the component
  // matches the planted one within 4 of its sigmas (sigma / sqrt(r)).
  const Reliability& before = adjustment.quality().reliability;
  const auto u = before.first[k];
  CHECK(std::abs(before.gross_error[u] - kError) <
        4 * kImageSigma / std::sqrt(before.redundancy[u]));

  const DataSnooping snooping = snoop_data(adjustment, {}, {});
  REQUIRE(adjustment.assessed());
  REQUIRE_FALSE(snooping.rejections.empty());
  const RejectedObservation& first = snooping.rejections.front();
  CHECK(first.observation == k);
  CHECK(first.round == 1);
  CHECK(first.critical == adjustment.settings().w_critical());
  CHECK(std::abs(first.w) > first.critical);
  CHECK(snooping.solves.solves == static_cast<int>(snooping.rejections.size()));
  CHECK(snooping.settled);
  CHECK(largest_rejectable_w(adjustment, {}) <= adjustment.settings().w_critical());
  // A clean component exceeds 3.29 with probability alpha0 = 0.001: of
  // about 500, none or one is expected. With the error alone rejected, the
  // solution is the one without it (both converged to 1e-4 sigma).
  CHECK(snooping.rejections.size() <= 2);
  if (snooping.rejections.size() == 1)
    CHECK(largest_difference_in_sigmas(problem, without_k, reference.quality().covariance) < 1e-3);
}

TEST_CASE("data snooping never rejects what may_reject forbids", "[lsq][procedures][snooping]") {
  auto bundle = make_pinhole_bundle({});
  const ObservationId k = bundle.problem.observation_count() / 2;
  Problem problem = with_planted_error(bundle.problem, k, 0, kError);
  AssessedAdjustment adjustment(problem, {}, {});
  REQUIRE(adjustment.solve().converged());

  int asked = 0, notified = 0;
  RejectionRules rules;
  rules.may_reject = [&](ObservationId i) {
    ++asked;
    return i != k;
  };
  rules.on_reject = [&](ObservationId i) {
    CHECK_FALSE(problem.observation(i).active);
    ++notified;
  };
  const DataSnooping snooping = snoop_data(adjustment, {}, rules);
  REQUIRE(adjustment.assessed());
  CHECK(asked > 0);
  CHECK(notified == static_cast<int>(snooping.rejections.size()));
  for (const RejectedObservation& rejected : snooping.rejections) CHECK(rejected.observation != k);
  CHECK(problem.observation(k).active);
  CHECK(snooping.settled);
  CHECK(largest_rejectable_w(adjustment, rules) <= adjustment.settings().w_critical());
}

TEST_CASE("data snooping stops at the rejection limit and reports it as not settled",
          "[lsq][procedures][snooping]") {
  auto bundle = make_pinhole_bundle({});
  const ObservationId k = bundle.problem.observation_count() / 2, l = k / 2;
  const Problem once = with_planted_error(bundle.problem, k, 0, kError);
  Problem problem = with_planted_error(once, l, 1, -kError);
  AssessedAdjustment adjustment(problem, {}, {});
  REQUIRE(adjustment.solve().converged());

  DataSnoopingOptions options;
  options.max_rejections = 1;
  const DataSnooping snooping = snoop_data(adjustment, options, {});
  REQUIRE(adjustment.assessed());
  REQUIRE(snooping.rejections.size() == 1);
  CHECK(snooping.solves.solves == 1);
  CHECK_FALSE(snooping.settled);
  // The other error is still there: its |w| exceeds the critical value.
  const ObservationId other = snooping.rejections.front().observation == k ? l : k;
  CHECK((snooping.rejections.front().observation == k ||
         snooping.rejections.front().observation == l));
  const Reliability& r = adjustment.quality().reliability;
  CHECK(std::max(std::abs(r.w[r.first[other]]), std::abs(r.w[r.first[other] + 1])) >
        adjustment.settings().w_critical());
}
