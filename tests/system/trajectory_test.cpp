// Flight data in: a simulated flight written as an SBET trajectory at
// 200 Hz with an events file (io/formats/flight_files.hpp), read back
// through the `trajectory` and `events` records, adjusts as the same block
// with per-photo gps, imu and v= records computed from the simulated motion
// at exposure: every parameter within 0.01 of its sigma, with a wander angle
// of 30 deg and with strips flown at headings 0 and 180 deg (the heading
// crosses 0/360 deg with the crab). And the synchronisation offset is
// recovered from the trajectory's velocities on strips flown at 35 and 95 m/s.
#include "alidade/io/formats/flight_files.hpp"
#include "alidade/io/project/project_parser.hpp"
#include "alidade/io/project/project_writer.hpp"
#include "io/formats/scratch_directory.hpp"
#include "system/simulated_adjustment.hpp"

#include <catch2/catch.hpp>

#include <fstream>
#include <numbers>

using namespace alidade;
using namespace alidade::models;

namespace {

constexpr double kDeg = std::numbers::pi / 180;

SimulationSpec flight_spec(double heading_rad, std::vector<double> velocities_m_s,
                           FrameKind frame = FrameKind::utm) {
  SimulationSpec spec = testing::small_spec(7);
  spec.frame.kind = frame;
  spec.frame.utm_zone = 31;
  spec.flights[0].strips = 4;
  spec.flights[0].photos_per_strip = 8;
  spec.flights[0].heading_rad = heading_rad;
  spec.flights[0].velocity_m_s = std::move(velocities_m_s);
  spec.sync_s = 0.002;
  spec.control_pattern = ControlPattern::grid;
  return spec;
}

void free_mount(Block& block) {
  testing::free_auxiliaries(block);
  block.estimates.push_back({"mount.m1.sync", std::nullopt, {}});
}

// The simulated block as a project reading its GPS and IMU from flight files.
Block through_flight_files(const Block& block, const std::filesystem::path& dir,
                           double wander_rad) {
  const std::string records = io::write_flight_files(block, dir, 200, wander_rad);
  {
    std::ofstream out(dir / "project.adj");
    io::write_project(io::without_trajectory_observations(block), out);
    out << records;
  }
  return io::parse_project(dir / "project.adj");
}

// The largest |x_a - x_b| / sigma_a over the photos, points and the mount.
double largest_normalised_difference(const testing::AdjustedBlock& a,
                                     const testing::AdjustedBlock& b) {
  std::vector<lsq::BlockId> blocks = a.built->photo;
  blocks.insert(blocks.end(), a.built->point.begin(), a.built->point.end());
  for (const auto* aux : {&a.built->lever, &a.built->boresight, &a.built->sync, &a.built->imu_rate})
    blocks.insert(blocks.end(), aux->begin(), aux->end());
  double worst = 0;
  for (const lsq::BlockId id : blocks) {
    if (id < 0) continue;
    const auto xa = a.built->problem.values(id);
    const auto xb = b.built->problem.values(id);
    for (int c = 0; c < static_cast<int>(xa.size()); ++c)
      worst = std::max(worst,
                       std::abs(xa[static_cast<std::size_t>(c)] - xb[static_cast<std::size_t>(c)]) /
                           a.sigma(id, c));
  }
  return worst;
}

void compare_with_records(double heading_rad, double wander_rad, FrameKind frame = FrameKind::utm) {
  SimulatedBlock sim = simulate(flight_spec(heading_rad, {60}, frame));
  free_mount(sim.block);
  const testing::ScratchDirectory dir("trajectory-system");
  const Block from_trajectory = through_flight_files(sim.block, dir.path(), wander_rad);
  REQUIRE(from_trajectory.gps.size() == sim.block.gps.size());
  const testing::AdjustedBlock records = testing::adjust(sim.block);
  const testing::AdjustedBlock trajectory = testing::adjust(from_trajectory);
  REQUIRE(records.covariance);
  REQUIRE(trajectory.covariance);
  REQUIRE(records.built->problem.block_count() == trajectory.built->problem.block_count());
  const double worst = largest_normalised_difference(records, trajectory);
  INFO("largest difference " << worst << " sigma");
  // The interpolation error at 200 Hz is below 1e-5 m and 5e-8 rad
  // (tests/models/simulation/simulated_trajectory_test.cpp), 2e-4 and 1e-3 of the
  // GPS and IMU sigmas: far below the 0.01 sigma asked for.
  CHECK(worst < 0.01);
}

}  // namespace

TEST_CASE("trajectory: an SBET flight with a 30 deg wander angle adjusts as its records",
          "[system][trajectory]") {
  compare_with_records(90 * kDeg, 30 * kDeg);
}

TEST_CASE("trajectory: strips across heading 0/360 adjust as their records",
          "[system][trajectory]") {
  compare_with_records(0.0, 0.0);
}

TEST_CASE("trajectory: a geocentric block adjusts as its records", "[system][trajectory]") {
  compare_with_records(90 * kDeg, 30 * kDeg, FrameKind::geocentric);
}

TEST_CASE("trajectory: dt from the trajectory's velocities at 35 and 95 m/s",
          "[system][trajectory]") {
  SimulatedBlock sim = simulate(flight_spec(90 * kDeg, {35, 95}));
  free_mount(sim.block);
  const testing::ScratchDirectory dir("trajectory-sync");
  const Block block = through_flight_files(sim.block, dir.path(), 30 * kDeg);
  for (const Photo& photo : block.photos) REQUIRE(photo.velocity_m_s);
  const testing::AdjustedBlock adjusted = testing::adjust(block);
  REQUIRE(adjusted.covariance);
  const lsq::BlockId sync = adjusted.built->sync[0];
  const double estimate_s = adjusted.built->problem.values(sync)[0];
  const double sigma_s = adjusted.sigma(sync, 0);
  INFO("dt " << estimate_s << " s, truth " << sim.truth.sync_s << " s, sigma " << sigma_s);
  // Within 3 sigma (P = 0.9973 for a correct sigma), and determined to a
  // third of its value or better.
  CHECK(std::abs(estimate_s - sim.truth.sync_s) < 3 * sigma_s);
  CHECK(sigma_s < sim.truth.sync_s / 3);
}
