// BAL camera observation model (see bal_camera_observation.hpp).
#include "alidade/models/observations/bal_camera_observation.hpp"

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace alidade::models {
namespace {

Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v(2), v(1), v(2), 0, -v(0), -v(1), v(0), 0;
  return m;
}

// a = sin t / t, b = (1 - cos t) / t^2, c = (t - sin t) / t^3 for t^2 = `t2`.
void rodrigues_coefficients(double t2, double& a, double& b, double& c) {
  if (t2 < 1e-8) {
    a = 1 - t2 / 6;
    b = 0.5 - t2 / 24;
    c = 1.0 / 6 - t2 / 120;
  } else {
    const double t = std::sqrt(t2);
    const double s = std::sin(t);
    const double h = std::sin(0.5 * t);
    a = s / t;
    b = 2 * h * h / t2;  // (1 - cos t) / t^2 without cancellation
    c = (t - s) / (t2 * t);
  }
}

}  // namespace

Eigen::Matrix3d angle_axis_matrix(const Eigen::Vector3d& w, Eigen::Matrix3d* right_jacobian) {
  double a, b, c;
  rodrigues_coefficients(w.squaredNorm(), a, b, c);
  const Eigen::Matrix3d W = cross_matrix(w);
  const Eigen::Matrix3d W2 = W * W;
  if (right_jacobian) *right_jacobian = Eigen::Matrix3d::Identity() - b * W + c * W2;
  return Eigen::Matrix3d::Identity() + a * W + b * W2;
}

namespace {

// One camera's rotation: the Rodrigues coefficients, R and J.
struct CameraRotation {
  double w[3];
  double a, b, c;
  Eigen::Matrix3d R, J;
  bool filled;
};

// The rotation of the camera whose angle-axis vector `w` points at,
// remembered per thread: every observation of a camera needs the same one
// (about 1700 per camera and pass on BAL problem-21). Direct-mapped by the
// address of the camera's block of 9; an entry is used only for the angles it
// was computed from, bit for bit, so a remembered rotation is the one
// computed afresh and the cache never changes a result.
const CameraRotation& camera_rotation(const double* w) {
  constexpr std::size_t kEntries = 256;
  thread_local std::array<CameraRotation, kEntries> cache{};
  CameraRotation& entry =
      cache[(reinterpret_cast<std::uintptr_t>(w) / (9 * sizeof(double))) % kEntries];
  if (!entry.filled || std::memcmp(entry.w, w, sizeof entry.w) != 0) {
    std::memcpy(entry.w, w, sizeof entry.w);
    const Eigen::Map<const Eigen::Vector3d> angles(w);
    rodrigues_coefficients(angles.squaredNorm(), entry.a, entry.b, entry.c);
    entry.R = angle_axis_matrix(angles, &entry.J);
    entry.filled = true;
  }
  return entry;
}

}  // namespace

bool BalCameraObservationModel::evaluate(const double* data, const double* const* blocks,
                                         double* residual, double* const* jacobians) const {
  const Eigen::Map<const Eigen::Vector2d> observed(data + BalObservationData::kPixelOffset);
  const Eigen::Map<const Eigen::Vector3d> w(blocks[0]);
  const Eigen::Map<const Eigen::Vector3d> t(blocks[0] + 3);
  const double f = blocks[0][6], k1 = blocks[0][7], k2 = blocks[0][8];
  const Eigen::Map<const Eigen::Vector3d> X(blocks[1]);

  if (!jacobians) {
    // Cost only: R X = X + a w x X + b w x (w x X), without forming R.
    const CameraRotation& rotation = camera_rotation(blocks[0]);
    const Eigen::Vector3d wX = w.cross(X);
    const Eigen::Vector3d P = X + rotation.a * wX + rotation.b * w.cross(wX) + t;
    if (P(2) == 0) return false;
    const Eigen::Vector2d p = -P.head<2>() / P(2);
    const double r2 = p.squaredNorm();
    Eigen::Map<Eigen::Vector2d> v(residual);
    v = f * (1 + r2 * (k1 + k2 * r2)) * p - observed;
    return v.allFinite();
  }
  const bool want_camera = jacobians[0] != nullptr;
  const CameraRotation& rotation = camera_rotation(blocks[0]);
  const Eigen::Matrix3d& R = rotation.R;
  const Eigen::Matrix3d& J = rotation.J;
  const Eigen::Vector3d P = R * X + t;
  if (P(2) == 0) return false;
  const Eigen::Vector2d p = -P.head<2>() / P(2);
  const double r2 = p.squaredNorm();
  const double distortion = 1 + r2 * (k1 + k2 * r2);
  Eigen::Map<Eigen::Vector2d> v(residual);
  v = f * distortion * p - observed;
  if (!v.allFinite()) return false;

  // d pixel / dP = d pixel / dp * dp / dP, with
  //   d pixel / dp = f (distortion I + 2 (k1 + 2 k2 r2) p p^T),
  //   dp / dP = -1/P_z [1 0 p_x; 0 1 p_y];
  // dP / dX = R, dP / dt = I, dP / dw = -R [X]x J.
  const Eigen::Matrix2d dpixel_dp =
      f * (distortion * Eigen::Matrix2d::Identity() + 2 * (k1 + 2 * k2 * r2) * p * p.transpose());
  Eigen::Matrix<double, 2, 3> dp_dP;
  dp_dP << 1, 0, p(0), 0, 1, p(1);
  dp_dP *= -1 / P(2);
  const Eigen::Matrix<double, 2, 3> dpixel_dP = dpixel_dp * dp_dP;
  const Eigen::Matrix<double, 2, 3> dpixel_dX = dpixel_dP * R;
  if (want_camera) {
    Jacobian<0> j(jacobians[0]);
    j.leftCols<3>() = -dpixel_dX * cross_matrix(X) * J;
    j.middleCols<3>(3) = dpixel_dP;
    j.col(6) = distortion * p;
    j.col(7) = f * r2 * p;
    j.col(8) = f * r2 * r2 * p;
  }
  if (jacobians[1]) {
    Jacobian<1> j(jacobians[1]);
    j = dpixel_dX;
  }
  return true;
}

}  // namespace alidade::models
