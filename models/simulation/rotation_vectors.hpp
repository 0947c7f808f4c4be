// Rotation vectors on SO(3): Exp (Rodrigues), Log (its inverse, angle in
// [0, pi]) and the inverse of the right Jacobian J_r, for which
// d/dt Exp(r(t)) = Exp(r) [J_r(r) r']_x, with (theta = |r|)
//   J_r^-1(r) = I + [r]_x / 2 + (1/theta^2 - (1 + cos theta)/(2 theta sin theta)) [r]_x^2.
#pragma once

#include <Eigen/Core>

namespace alidade::models::simulation {

Eigen::Matrix3d exp_rotation(const Eigen::Vector3d& r);
Eigen::Vector3d log_rotation(const Eigen::Matrix3d& rotation);
Eigen::Matrix3d right_jacobian_inverse(const Eigen::Vector3d& r);

}  // namespace alidade::models::simulation
