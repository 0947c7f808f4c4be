// The rejection guard (models/pipeline/rejection_guard.hpp) on simulated
// blocks: planted blunders in good data are rejected without a warning of a
// group, photo or sensor, and the rejection count is compared with alpha's
// (counted here from the result's observations, not from the guard); the
// same block with the IMU's roll and pitch swapped loses its IMU group to
// data snooping, and the guard names that group.
#include "alidade/models/pipeline/adjust_block.hpp"
#include "system/planted_blunders.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <utility>

using namespace alidade;

namespace {

models::AdjustmentResult snooped(models::Block block) {
  block.adjust.snooping = true;
  models::AdjustOptions options;
  options.threads = 2;
  models::AdjustmentResult result = models::adjust_block(std::move(block), options);
  INFO(result.summary.message);
  REQUIRE(result.summary.converged());
  return result;
}

bool warned(const models::AdjustmentResult& result, const std::string& check) {
  return std::any_of(result.warnings.begin(), result.warnings.end(),
                     [&](const models::Warning& w) { return w.check == check; });
}

}  // namespace

TEST_CASE("rejection guard: planted blunders are rejected without a group, photo or sensor warning",
          "[system][rejections]") {
  models::SimulatedBlock sim = testing::robust_test_block();
  const std::vector<testing::Blunder> blunders = testing::plant_blunders(sim.block);
  const models::AdjustmentResult result = snooped(sim.block);
  for (const auto& w : result.warnings) UNSCOPED_INFO(w.check << ": " << w.message);
  CHECK(result.rejections.size() >= blunders.size());
  CHECK_FALSE(warned(result, "group_rejections"));
  CHECK_FALSE(warned(result, "photo_rejections"));
  CHECK_FALSE(warned(result, "sensor_rejections"));
  std::int64_t tested = 0, rejected = 0;
  for (const auto& o : result.observations) {
    tested += static_cast<std::int64_t>(o.residual.size());
    rejected += o.rejected ? 1 : 0;
  }
  const models::RejectionCheck& check = result.rejection_check;
  CHECK(check.performed);
  CHECK(check.tested == tested);
  CHECK(check.rejected == rejected);
  CHECK(check.expected == Approx(result.settings.alpha0 * static_cast<double>(tested)));
}

TEST_CASE("rejection guard: roll and pitch swapped lose the IMU group, and the guard names it",
          "[system][rejections]") {
  // The boresight free, as in a boresight calibration (with the lever arm and
  // the drift free too the swapped block does not converge).
  models::SimulatedBlock sim = models::simulate(testing::small_spec(5));
  sim.block.estimates.push_back({"mount.m1.boresight", std::nullopt, {}});
  for (models::ImuObservation& imu : sim.block.imu) std::swap(imu.rph_rad[0], imu.rph_rad[1]);
  const models::AdjustmentResult result = snooped(sim.block);
  std::int64_t imu_rejected = 0;
  for (const auto& o : result.observations)
    if (o.kind == models::ObservationKind::imu && o.rejected) ++imu_rejected;
  INFO("IMU epochs rejected: " << imu_rejected << " of " << sim.block.imu.size());
  REQUIRE(static_cast<double>(imu_rejected) >
          result.block.adjust.max_rejected_share * static_cast<double>(sim.block.imu.size()));
  const auto guard =
      std::find_if(result.warnings.begin(), result.warnings.end(),
                   [](const models::Warning& w) { return w.check == "group_rejections"; });
  REQUIRE(guard != result.warnings.end());
  CHECK_THAT(guard->message, Catch::StartsWith("group imu lost " + std::to_string(imu_rejected)));
}
