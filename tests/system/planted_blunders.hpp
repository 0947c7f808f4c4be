// Test support for robust reweighting: the reliability tests' small block
// with its auxiliary parameters free, and gross errors of 10 to 30 sigma
// planted in its image, GPS and IMU observations.
#pragma once

#include "alidade/models/pipeline/adjust_block.hpp"
#include "system/simulated_adjustment.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <utility>
#include <vector>

namespace alidade::testing {

// The reliability tests' small block (small_spec), seed 5, with boresight,
// lever arm and heading drift rate free.
inline models::SimulatedBlock robust_test_block() {
  models::SimulatedBlock sim = models::simulate(small_spec(5));
  free_auxiliaries(sim.block);
  return sim;
}

struct Blunder {
  models::ObservationKind kind;
  int index;
  double sigmas;  // size in a priori sigmas
};

// Three image blunders (20, 25, 30 sigma) on points of the most rays, on
// different photos and points; two GPS (10 and 20 sigma, along X) and two
// IMU blunders (15 and 25 sigma, roll) on photos of the first strip, so that
// they pull the lever arm and the boresight the same way.
inline std::vector<Blunder> plant_blunders(models::Block& block) {
  using models::ObservationKind;
  std::vector<Blunder> out;
  std::vector<int> rays(block.points.size(), 0);
  for (const auto& image : block.images) ++rays[image.point];
  std::vector<int> order(block.images.size());
  for (int i = 0; i < static_cast<int>(order.size()); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return rays[block.images[a].point] > rays[block.images[b].point];
  });
  std::vector<int> photos, points;
  const double image_sigmas[] = {20, 25, 30};
  for (const int i : order) {
    if (out.size() == 3) break;
    auto& image = block.images[i];
    if (std::count(photos.begin(), photos.end(), image.photo) ||
        std::count(points.begin(), points.end(), image.point))
      continue;
    const double size = image_sigmas[out.size()];
    image.xy_m[out.size() % 2] += size * block.sigmas.image_m[out.size() % 2];
    photos.push_back(image.photo);
    points.push_back(image.point);
    out.push_back({ObservationKind::image, i, size});
  }
  std::vector<int> first_strip;
  for (int k = 0; k < static_cast<int>(block.gps.size()); ++k)
    if (block.photos[block.gps[k].photo].strip == 0) first_strip.push_back(k);
  REQUIRE(first_strip.size() >= 5);
  block.gps[first_strip[1]].position_m.x() += 10 * block.sigmas.gps_m.x();
  block.gps[first_strip[3]].position_m.x() += 20 * block.sigmas.gps_m.x();
  out.push_back({ObservationKind::gps, first_strip[1], 10});
  out.push_back({ObservationKind::gps, first_strip[3], 20});
  std::vector<int> first_strip_imu;
  for (int k = 0; k < static_cast<int>(block.imu.size()); ++k)
    if (block.photos[block.imu[k].photo].strip == 0) first_strip_imu.push_back(k);
  REQUIRE(first_strip_imu.size() >= 5);
  block.imu[first_strip_imu[2]].rph_rad.x() += 15 * block.sigmas.imu_rad.x();
  block.imu[first_strip_imu[4]].rph_rad.x() += 25 * block.sigmas.imu_rad.x();
  out.push_back({ObservationKind::imu, first_strip_imu[2], 15});
  out.push_back({ObservationKind::imu, first_strip_imu[4], 25});
  return out;
}

// The result's entry of the blundered observation.
inline const models::ObservationResult& observation_of(const models::AdjustmentResult& result,
                                                       const Blunder& b) {
  const auto it = std::find_if(
      result.observations.begin(), result.observations.end(),
      [&](const models::ObservationResult& o) { return o.kind == b.kind && o.index == b.index; });
  REQUIRE(it != result.observations.end());
  return *it;
}

}  // namespace alidade::testing
