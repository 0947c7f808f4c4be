// The Bundle Adjustment in the Large (BAL, Snavely) camera: one measured
// pixel of one point in one photo.
//
//   P = R(w) X + t                         (point in camera axes)
//   p = -(P_x, P_y) / P_z                  (the camera looks along -z)
//   residual = f (1 + k1 |p|^2 + k2 |p|^4) p - (x, y)          (2, pixels)
//
// computed minus observed, pixels, origin at the image centre. R(w) is the
// rotation about the axis w / |w| by the angle |w| (Rodrigues):
//
//   R(w) = I + a [w]x + b [w]x^2,   a = sin t / t,  b = (1 - cos t) / t^2,  t = |w|,
//
// and its derivative applied to a point v is
//
//   d(R(w) v) / dw = -R(w) [v]x J(w),   J(w) = I - b [w]x + c [w]x^2,  c = (t - sin t) / t^3
//
// (J is the right Jacobian of SO(3): R(w + dw) = R(w) exp([J(w) dw]x) to first
// order). Below t = 1e-4 a, b and c come from their Taylor series
// (1 - t^2/6, 1/2 - t^2/24, 1/6 - t^2/120; the next terms are below 1e-18),
// so w = 0 is handled exactly.
//
// Blocks: 0 camera (w 3 rad, t 3, f pixels, k1, k2), the BAL order;
//         1 point (X 3).
// Data (2, BalObservationData): measured pixel x, y.
// evaluate() returns false only where the model is undefined: P_z = 0 or a
// non-finite result. As in the BAL reference, a point behind the camera
// (P_z > 0) is not rejected.
#pragma once

#include "alidade/lsq/observation_model.hpp"

#include <Eigen/Core>

#include <array>

namespace alidade::models {

// The data of one BAL observation: the offsets the model reads it at and its
// size, the values by name, and the array the BAL reader passes.
struct BalObservationData {
  static constexpr int kPixelOffset = 0;  // measured x, y (2)
  static constexpr int kSize = kPixelOffset + 2;

  Eigen::Vector2d xy_px;  // measured pixel, origin at the image centre

  std::array<double, kSize> to_array() const {
    std::array<double, kSize> data;
    data[kPixelOffset + 0] = xy_px.x();
    data[kPixelOffset + 1] = xy_px.y();
    return data;
  }
};

// R(w) and, when `right_jacobian` is not null, J(w).
Eigen::Matrix3d angle_axis_matrix(const Eigen::Vector3d& w, Eigen::Matrix3d* right_jacobian);

class BalCameraObservationModel final : public lsq::SizedObservationModel<2, 2, 9, 3> {
 public:
  std::string kind() const override { return "bal image"; }
  bool evaluate(const double* data, const double* const* blocks, double* residual,
                double* const* jacobians) const override;
};

static_assert(BalObservationData::kSize == BalCameraObservationModel::kDataSize);

}  // namespace alidade::models
