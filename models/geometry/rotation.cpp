// Rotation matrices, their derivatives and angle extraction (see rotation.hpp).
#include "alidade/models/geometry/rotation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace alidade::models {

Eigen::Matrix3d rotation_x(double angle_rad) {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  Eigen::Matrix3d r;
  r << 1, 0, 0, 0, c, -s, 0, s, c;
  return r;
}

Eigen::Matrix3d rotation_y(double angle_rad) {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  Eigen::Matrix3d r;
  r << c, 0, s, 0, 1, 0, -s, 0, c;
  return r;
}

Eigen::Matrix3d rotation_z(double angle_rad) {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  Eigen::Matrix3d r;
  r << c, -s, 0, s, c, 0, 0, 0, 1;
  return r;
}

Eigen::Matrix3d rotation_opk(const Eigen::Vector3d& opk_rad) {
  // Associated as in rotation_opk_and_derivatives, so both give the same R.
  return rotation_x(opk_rad(0)) * (rotation_y(opk_rad(1)) * rotation_z(opk_rad(2)));
}

RotationAndDerivatives rotation_opk_and_derivatives(const Eigen::Vector3d& opk_rad) {
  const Eigen::Matrix3d rx = rotation_x(opk_rad(0));
  const Eigen::Matrix3d ryz = rotation_y(opk_rad(1)) * rotation_z(opk_rad(2));
  RotationAndDerivatives out;
  out.r = rx * ryz;
  // [ex] R: rows (0, -R_3., R_2.).
  out.d_r[0].row(0).setZero();
  out.d_r[0].row(1) = -out.r.row(2);
  out.d_r[0].row(2) = out.r.row(1);
  // Rx [ey] (Ry Rz), with [ey] M = rows (M_3., 0, -M_1.).
  Eigen::Matrix3d ey_ryz;
  ey_ryz.row(0) = ryz.row(2);
  ey_ryz.row(1).setZero();
  ey_ryz.row(2) = -ryz.row(0);
  out.d_r[1] = rx * ey_ryz;
  // R [ez]: columns (R_.2, -R_.1, 0).
  out.d_r[2].col(0) = out.r.col(1);
  out.d_r[2].col(1) = -out.r.col(0);
  out.d_r[2].col(2).setZero();
  return out;
}

Eigen::Vector3d opk_from_rotation(const Eigen::Matrix3d& r) {
  const double phi = std::asin(std::clamp(r(0, 2), -1.0, 1.0));
  return {std::atan2(-r(1, 2), r(2, 2)), phi, std::atan2(-r(0, 1), r(0, 0))};
}

Eigen::Matrix3d rotation_rph(const Eigen::Vector3d& rph_rad) {
  return rotation_z(rph_rad(2)) * rotation_y(rph_rad(1)) * rotation_x(rph_rad(0));
}

Eigen::Vector3d rph_from_matrix(const Eigen::Matrix3d& l) {
  return {std::atan2(l(2, 1), l(2, 2)), std::asin(-l(2, 0)), std::atan2(l(1, 0), l(0, 0))};
}

Eigen::Matrix<double, 3, 9> rph_wrt_matrix(const Eigen::Matrix3d& l) {
  Eigen::Matrix<double, 3, 9> d = Eigen::Matrix<double, 3, 9>::Zero();
  // Roll = atan2(L32, L33)
  const double roll_norm = l(2, 1) * l(2, 1) + l(2, 2) * l(2, 2);
  d(0, 3 * 2 + 1) = l(2, 2) / roll_norm;
  d(0, 3 * 2 + 2) = -l(2, 1) / roll_norm;
  // Pitch = asin(-L31)
  d(1, 3 * 2 + 0) = -1.0 / std::sqrt(1.0 - l(2, 0) * l(2, 0));
  // Heading = atan2(L21, L11)
  const double heading_norm = l(1, 0) * l(1, 0) + l(0, 0) * l(0, 0);
  d(2, 3 * 1 + 0) = l(0, 0) / heading_norm;
  d(2, 3 * 0 + 0) = -l(1, 0) / heading_norm;
  return d;
}

Eigen::Matrix3d ned_from_enu() {
  Eigen::Matrix3d p;
  p << 0, 1, 0, 1, 0, 0, 0, 0, -1;
  return p;
}

Eigen::Matrix3d camera_from_body_axes() {
  return Eigen::Vector3d(1, -1, -1).asDiagonal();
}

double wrap_angle(double angle_rad) {
  const double wrapped = std::remainder(angle_rad, 2 * std::numbers::pi);
  return wrapped <= -std::numbers::pi ? wrapped + 2 * std::numbers::pi : wrapped;
}

}  // namespace alidade::models
