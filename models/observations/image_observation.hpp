// Collinearity: one measured image point of one tie or control point.
//
//   residual = (x0 + dx - c u_x/u_z - x,  y0 + dy - c u_y/u_z - y)     (2, m)
//   u = R_c^T (P - X0)          (object vector in camera axes)
//
// computed minus observed, image coordinates in metres; (dx, dy) is the
// self-calibration correction at the measured point (camera.hpp), so the
// residual is zero exactly when the image vector (x - x0 - dx, y - y0 - dy, -c)
// is parallel to u, with u_z < 0 (the camera looks along -z).
//
// Frames: R_c rotates camera vectors into the object frame,
//   geocentric: R_c = T(lambda, phi) R(omega, phi, kappa), T the local-level
//               ENU -> ECEF rotation at the geodetic position of the projection
//               centre X0 (so the Jacobian wrt X0 contains dT/dX0);
//   utm:        R_c = R(omega, phi, kappa) with (E, N, h) taken as Cartesian:
//               no earth-curvature or map-projection correction is applied.
//               The conformal projection keeps angles, and its scale k and the
//               height reduction are absorbed in the scale of the block; the
//               neglected curvature displaces a point at distance d from the
//               nadir by about d^2/(2 R) in height (8 cm at d = 1 km), which is
//               the user's choice of frame to accept (geocentric is rigorous);
//   local:      R_c = R(omega, phi, kappa) (the tangent plane is Cartesian).
//
// Blocks: 0 photo exterior orientation (X0, Y0, Z0 m in frame axes,
//         omega, phi, kappa rad); 1 point (X, Y, Z m in frame axes);
//         2 camera calibration: Brown 8 (c, x0, y0, k1, k2, k3, p1, p2) or
//         Ebner 15 (c, x0, y0, b1..b12), see camera.hpp.
// Data (2): measured x, y (m), laid out as ImageObservationData.
// evaluate() returns false when u_z >= 0 (the point is not in front of the camera).
#pragma once

#include "alidade/lsq/observation_model.hpp"
#include "alidade/models/block.hpp"
#include "alidade/models/geometry/camera.hpp"

#include <Eigen/Core>

#include <array>

namespace alidade::models {

// The data of one image observation: the offsets the model reads it at and
// its size, the values by name, and the array the problem builder passes.
struct ImageObservationData {
  static constexpr int kXyOffset = 0;  // measured x, y (2)
  static constexpr int kSize = kXyOffset + 2;

  Eigen::Vector2d xy_m;  // measured image coordinates (m)

  std::array<double, kSize> to_array() const {
    std::array<double, kSize> data;
    data[kXyOffset + 0] = xy_m.x();
    data[kXyOffset + 1] = xy_m.y();
    return data;
  }
};

template <class Calibration>
class ImageObservationModel final
    : public lsq::SizedObservationModel<2, 2, 6, 3, Calibration::kSize> {
 public:
  ImageObservationModel(const Frame& frame, Calibration calibration)
      : geocentric_(frame.kind == FrameKind::geocentric), calibration_(calibration) {}

  std::string kind() const override { return "image"; }
  bool evaluate(const double* data, const double* const* blocks, double* residual,
                double* const* jacobians) const override;

 private:
  bool geocentric_;
  Calibration calibration_;
};

extern template class ImageObservationModel<BrownCalibration>;
extern template class ImageObservationModel<EbnerCalibration>;

static_assert(ImageObservationData::kSize == ImageObservationModel<BrownCalibration>::kDataSize);
static_assert(ImageObservationData::kSize == ImageObservationModel<EbnerCalibration>::kDataSize);

}  // namespace alidade::models
