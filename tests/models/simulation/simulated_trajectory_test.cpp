// The simulated trajectory (models/simulation/simulated_trajectory.hpp): a
// smooth physical motion through the block's exposures. At 200 Hz the
// trajectory interpolated at each exposure (models/trajectory/) gives the
// photo's own GPS and IMU records and velocity; between epochs the stated
// velocity is the derivative of the positions and the attitude changes
// smoothly; in every frame.
#include "alidade/models/simulation/simulated_trajectory.hpp"

#include "alidade/models/geometry/frames.hpp"
#include "alidade/models/geometry/rotation.hpp"
#include "alidade/models/simulation/simulator.hpp"
#include "alidade/models/trajectory/trajectory_frame.hpp"
#include "alidade/models/trajectory/trajectory_lookup.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace alidade::models;
using alidade::models::simulation::simulate_trajectory;

namespace {

constexpr double kDeg = std::numbers::pi / 180;

SimulatedBlock block_in(FrameKind kind, double heading_rad) {
  SimulationSpec spec;
  spec.frame.kind = kind;
  spec.frame.utm_zone = 31;
  spec.frame.origin_lat = spec.area_lat_rad;
  spec.frame.origin_lon = spec.area_lon_rad;
  spec.flights[0].strips = 2;
  spec.flights[0].photos_per_strip = 6;
  spec.flights[0].heading_rad = heading_rad;
  spec.sync_s = 0.002;
  return simulate(spec);
}

}  // namespace

TEST_CASE("simulated trajectory: interpolated at the exposures it gives the photo records",
          "[trajectory][simulation]") {
  double worst_position_m = 0, worst_angle_rad = 0;
  for (const FrameKind kind : {FrameKind::local, FrameKind::utm, FrameKind::geocentric}) {
    for (const double heading : {90 * kDeg, 0.0}) {
      const SimulatedBlock sim = block_in(kind, heading);
      const Block& block = sim.block;
      const EpochTrajectory trajectory("sim", simulate_trajectory(block, 200));
      for (const GpsObservation& gps : block.gps) {
        const Photo& photo = block.photos[static_cast<std::size_t>(gps.photo)];
        const TrajectoryLookup at = state_at_time(trajectory, photo.t_s, 0.01);
        REQUIRE(at.status == LookupStatus::inside);
        // Position: the exposure lies between samples 5 ms apart; the motion
        // is C^1 with accelerations of some m/s^2, so the Hermite error is
        // below |p'''| h^3 / 72 + rounding: 1e-5 m is 2e-4 of the 5 cm GPS sigma.
        const Eigen::Vector3d p = frame_from_ecef(block.frame, at.state.p_ecef_m);
        CHECK((p - gps.position_m).norm() < 1e-5);
        const Eigen::Vector3d v =
            frame_velocity(block.frame, at.state.p_ecef_m, at.state.v_ecef_m_s);
        CHECK((v - *photo.velocity_m_s).norm() < 1e-3);  // 1e-5 of 60 m/s
        const auto same_photo = [&](const ImuObservation& o) { return o.photo == gps.photo; };
        const auto imu_it = std::find_if(block.imu.begin(), block.imu.end(), same_photo);
        REQUIRE(imu_it != block.imu.end());
        const ImuObservation& imu = *imu_it;
        // Attitude: C^1 as well; the chord of the attitude curve over 5 ms
        // errs by |w'| h^2 / 8 with angular accelerations of some 0.01
        // rad/s^2 (the 1 deg tilts change from photo to photo):
        // 5e-8 rad is 1e-3 of the 0.003 deg IMU sigma.
        const Eigen::Matrix3d d =
            rotation_rph(imu.rph_rad).transpose() * rotation_rph(at.state.rph_rad);
        // The angle of d from the identity is |d - I|_F / sqrt(2) to first
        // order (acos of the trace is limited to 2e-8 by rounding).
        CHECK((d - Eigen::Matrix3d::Identity()).norm() / std::sqrt(2.0) < 5e-8);
        worst_position_m = std::max(worst_position_m, (p - gps.position_m).norm());
        worst_angle_rad =
            std::max(worst_angle_rad, (d - Eigen::Matrix3d::Identity()).norm() / std::sqrt(2.0));
      }
    }
  }
  WARN("largest interpolation error at exposure: " << worst_position_m << " m, " << worst_angle_rad
                                                   << " rad");
}

TEST_CASE("simulated trajectory: velocities are the derivative of the positions",
          "[trajectory][simulation]") {
  const SimulatedBlock sim = block_in(FrameKind::utm, 90 * kDeg);
  const std::vector<TrajectoryEpoch> epochs = simulate_trajectory(sim.block, 200);
  REQUIRE(epochs.size() > 1000);
  double worst = 0;
  for (std::size_t i = 1; i + 1 < epochs.size(); i += 97) {
    const Eigen::Vector3d before = ecef_from_geodetic(epochs[i - 1].position);
    const Eigen::Vector3d after = ecef_from_geodetic(epochs[i + 1].position);
    const Eigen::Vector3d slope = (after - before) / (epochs[i + 1].t_s - epochs[i - 1].t_s);
    const Geodetic& g = epochs[i].position;
    const Eigen::Vector3d v = ecef_from_ned(g.lat_rad, g.lon_rad) * *epochs[i].v_ned_m_s;
    worst = std::max(worst, (slope - v).norm());
  }
  // The central difference over 10 ms errs by |p'''| h^2 / 6 (p''' of some
  // m/s^3: 1e-4 m/s) where the cubic does not change; a knot inside the
  // interval adds the acceleration jump times h / 4, 2e-2 m/s at most.
  CHECK(worst < 0.05);
  INFO("worst velocity mismatch " << worst << " m/s");
}
