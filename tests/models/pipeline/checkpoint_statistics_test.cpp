// Tests of models/pipeline/component_statistics and checkpoint_statistics:
// the statistics per axis skip what is not a number, so a coordinate not
// given changes the count of its axis only; values worked out by hand.
#include "alidade/models/pipeline/checkpoint_statistics.hpp"

#include "alidade/models/pipeline/adjustment_result.hpp"
#include "alidade/models/pipeline/component_statistics.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace alidade;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

// Sums of a few squares of decimals: exact to a few ulp, 1e-15 is ample.
constexpr double kRounding = 1e-15;

}  // namespace

TEST_CASE("component statistics skip values that are not finite") {
  models::ComponentAccumulator accumulator;
  for (const double x : {0.3, kNaN, -0.4, std::numeric_limits<double>::infinity()})
    accumulator.add(x);
  const models::ComponentStatistics s = accumulator.statistics();
  CHECK(s.count == 2);
  CHECK(s.rms == Approx(std::sqrt((0.09 + 0.16) / 2)).margin(kRounding));
  CHECK(s.mean == Approx(-0.05).margin(kRounding));
  CHECK(s.largest_abs == 0.4);
}

TEST_CASE("component statistics of no value are not a number") {
  const models::ComponentStatistics s = models::ComponentAccumulator().statistics();
  CHECK(s.count == 0);
  CHECK(std::isnan(s.rms));
  CHECK(std::isnan(s.mean));
  CHECK(std::isnan(s.largest_abs));
}

TEST_CASE("check-point statistics: a height not given is left out of H only") {
  models::AdjustmentResult result;
  result.checkpoints = {{"k1", {0.12, -0.08, 0.21}, 6, ""},
                        {"k2", {-0.05, 0.15, kNaN}, 4, ""},
                        {"k3", Eigen::Vector3d::Zero(), 1, "seen in one photo only"}};
  const models::CheckpointStatistics s = models::checkpoint_statistics(result);
  CHECK(s.intersected == 2);
  CHECK(s.difference[0].count == 2);
  CHECK(s.difference[1].count == 2);
  CHECK(s.difference[2].count == 1);
  CHECK(s.difference[0].rms == Approx(std::sqrt((0.0144 + 0.0025) / 2)).margin(kRounding));
  CHECK(s.difference[0].mean == Approx(0.035).margin(kRounding));  // given - intersected
  CHECK(s.difference[1].largest_abs == 0.15);
  CHECK(s.difference[2].rms == Approx(0.21).margin(kRounding));  // k1 alone, not NaN
  // After an adjustment there are no predicted sigmas.
  CHECK(s.predicted_sigma[0].count == 0);
  CHECK(std::isnan(s.observed_over_predicted[0]));
}

TEST_CASE("check-point statistics: the predicted RMS over the compared components") {
  models::AdjustmentResult result;
  result.checkpoints = {{"k1", {0.3, 0.1, kNaN}, 6, ""}, {"k2", {0.4, -0.1, 0.2}, 5, ""}};
  result.checkpoints[0].predicted_sigma = {0.1, 0.1, 0.5};  // sH without a dH: not counted
  result.checkpoints[1].predicted_sigma = {0.2, 0.1, 0.1};
  const models::CheckpointStatistics s = models::checkpoint_statistics(result);
  CHECK(s.predicted_sigma[0].rms == Approx(std::sqrt((0.01 + 0.04) / 2)).margin(kRounding));
  CHECK(s.predicted_sigma[2].count == 1);
  CHECK(s.predicted_sigma[2].rms == Approx(0.1).margin(kRounding));
  CHECK(s.observed_over_predicted[2] == Approx(2.0).margin(kRounding));  // 0.2 / 0.1
  CHECK(s.observed_over_predicted[1] == Approx(1.0).margin(kRounding));  // 0.1 / 0.1
}
