// The state of a trajectory at an exposure time t between two epochs a and b
// (t_a <= t <= t_b, h = t_b - t_a, s = (t - t_a) / h):
//
//  - position: cubic Hermite interpolation in ECEF,
//      p(s) = h00 p_a + h10 h v_a + h01 p_b + h11 h v_b,
//      h00 = 2s^3 - 3s^2 + 1, h10 = s^3 - 2s^2 + s, h01 = -2s^3 + 3s^2, h11 = s^3 - s^2,
//    with the epochs' velocities rotated from N E D into ECEF at each epoch;
//    its derivative is the antenna velocity at t. Without velocities at
//    both epochs: linear, p = (1 - s) p_a + s p_b, velocity (p_b - p_a) / h.
//  - attitude: the body -> ECEF rotations C = T_ned(a) L_a of the two epochs
//    are interpolated along the geodesic of SO(3) (quaternion slerp, the
//    shorter arc), and the result is expressed relative to N E D at the
//    interpolated position. Angles are never interpolated, so a heading
//    crossing 0/360 deg interpolates as any other.
//  - per-epoch sigmas: linear in s when both epochs give them.
//
// The interpolation error of a C^4 motion is h^4 |p''''| / 384 in position;
// at 200 Hz (h = 5 ms) and 10 m/s^2 manoeuvres it is below 1e-6 m.
#pragma once

#include "alidade/models/trajectory/trajectory.hpp"

#include <Eigen/Core>

#include <optional>

namespace alidade::models {

struct ExposureState {
  Eigen::Vector3d p_ecef_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_ecef_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d rph_rad = Eigen::Vector3d::Zero();  // relative to N E D at p_ecef_m
  std::optional<Eigen::Vector3d> sigma_ned_m;
  std::optional<Eigen::Vector3d> sigma_rph_rad;
};

ExposureState interpolate_epochs(const TrajectoryEpoch& a, const TrajectoryEpoch& b, double t_s);

// Geodesic interpolation of two rotations: s = 0 gives a, s = 1 gives b.
Eigen::Matrix3d slerp_rotation(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b, double s);

}  // namespace alidade::models
