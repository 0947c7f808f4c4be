// A smooth GNSS/INS trajectory through a simulated block's exposures, for
// writing as an SBET file with an events file (docs/simulation.md,
// "Trajectories").
//
// The motion passes through every photo's observed state at its exposure
// time t_i: the GPS antenna position P_i (frame coordinates, the block's
// gps record: truth, synchronisation, drift and noise included), the antenna
// velocity V_i (the photo's v=) and the IMU attitude L_i relative to
// local-level N E D (the block's imu record), so per-photo GPS and IMU
// records computed from the motion at exposure are exactly the block's. The
// noise is therefore per photo: what differs between the trajectory and the
// records is only the trajectory's interpolation error.
//
// Between consecutive exposures (t_a, t_b), h = t_b - t_a, s = (t - t_a)/h:
//  - position: cubic Hermite in frame coordinates through P_a, P_b with the
//    derivatives V_a, V_b; the velocity is its derivative (C^1 motion);
//  - attitude: C(s) = C_a Exp(r(s)) with C = T_ned L the body -> ECEF
//    rotation, r a cubic Hermite in rotation vectors, r(0) = 0, r(1) =
//    theta = Log(C_a^T C_b), r'(0) = h w_a, r'(1) = h J_r(theta)^-1 w_b, so
//    that the body angular rate is w_a at t_a and w_b at t_b (J_r the right
//    Jacobian of SO(3)): the attitude is C^1 as well. The rate w_i at an
//    exposure is the difference quotient of the neighbouring exposures of
//    its strip (one-sided at the strip ends, zero for a lone photo).
//  - before the first and after the last exposure, `margin_s` of straight
//    motion at constant velocity and angular rate.
// Epochs are sampled at `rate_hz` on a grid of multiples of 1/rate_hz.
// Needs every photo with a full gps and imu record and v=; one mount.
#pragma once

#include "alidade/models/block.hpp"
#include "alidade/models/trajectory/trajectory.hpp"

#include <vector>

namespace alidade::models::simulation {

std::vector<TrajectoryEpoch> simulate_trajectory(const Block& block, double rate_hz,
                                                 double margin_s = 1.0);

}  // namespace alidade::models::simulation
