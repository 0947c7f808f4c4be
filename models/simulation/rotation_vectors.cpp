// Exp, Log and J_r^-1 of rotation vectors (see rotation_vectors.hpp).
#include "alidade/models/simulation/rotation_vectors.hpp"

#include <Eigen/Geometry>

#include <cmath>

namespace alidade::models::simulation {

namespace {

Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& r) {
  Eigen::Matrix3d m;
  m << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  return m;
}

}  // namespace

Eigen::Matrix3d exp_rotation(const Eigen::Vector3d& r) {
  const double angle = r.norm();
  if (angle < 1e-12) return Eigen::Matrix3d::Identity() + cross_matrix(r);
  return Eigen::AngleAxisd(angle, r / angle).toRotationMatrix();
}

Eigen::Vector3d log_rotation(const Eigen::Matrix3d& rotation) {
  const Eigen::AngleAxisd axis_angle(rotation);
  return axis_angle.angle() * axis_angle.axis();
}

Eigen::Matrix3d right_jacobian_inverse(const Eigen::Vector3d& r) {
  const double theta = r.norm();
  const Eigen::Matrix3d k = cross_matrix(r);
  // Series below 1e-4 rad: 1/theta^2 - (1 + cos)/(2 theta sin) = 1/12 + theta^2/720.
  const double c =
      theta < 1e-4 ? 1.0 / 12 + theta * theta / 720
                   : 1 / (theta * theta) - (1 + std::cos(theta)) / (2 * theta * std::sin(theta));
  return Eigen::Matrix3d::Identity() + 0.5 * k + c * k * k;
}

}  // namespace alidade::models::simulation
