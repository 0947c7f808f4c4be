// Trajectory states in a block's frame (docs/project-format.md, "Frames and
// axes"): the antenna position in frame coordinates (ECEF X Y Z for
// geocentric, UTM E N h for utm, tangent-plane E N U at the origin for
// local) and the antenna velocity in frame axes, all through GeographicLib
// (models/geometry/frames.hpp). The velocity is the derivative of the frame
// coordinates along the motion, found by a central difference over
// +-kVelocityStepS of the straight ECEF motion p +- v dt (the frame maps are
// smooth on that scale: the error is below 1e-9 relative).
#pragma once

#include "alidade/models/block.hpp"

#include <Eigen/Core>

namespace alidade::models {

inline constexpr double kVelocityStepS = 0.01;

Eigen::Vector3d frame_from_ecef(const Frame& frame, const Eigen::Vector3d& p_ecef_m);
Eigen::Vector3d ecef_from_frame(const Frame& frame, const Eigen::Vector3d& p_frame_m);

// d(frame coordinates)/dt of the motion through p with ECEF velocity v.
Eigen::Vector3d frame_velocity(const Frame& frame, const Eigen::Vector3d& p_ecef_m,
                               const Eigen::Vector3d& v_ecef_m_s);
// The ECEF velocity of the motion through frame point p with frame velocity v.
Eigen::Vector3d ecef_velocity(const Frame& frame, const Eigen::Vector3d& p_frame_m,
                              const Eigen::Vector3d& v_frame_m_s);

}  // namespace alidade::models
