// Brown and Ebner self-calibration corrections and the image vector (see camera.hpp).
#include "alidade/models/geometry/camera.hpp"

namespace alidade::models {

Eigen::Vector2d BrownCalibration::correction(const Block& calibration, const Eigen::Vector2d& xy_m,
                                             Eigen::Matrix<double, 2, kSize>* d_calibration) const {
  const double xb = xy_m(0) - calibration(1);
  const double yb = xy_m(1) - calibration(2);
  const double k1 = calibration(3), k2 = calibration(4), k3 = calibration(5);
  const double p1 = calibration(6), p2 = calibration(7);
  const double r2 = xb * xb + yb * yb;
  const double rho = r2 * (k1 + r2 * (k2 + r2 * k3));
  const Eigen::Vector2d d(xb * rho + p1 * (r2 + 2 * xb * xb) + 2 * p2 * xb * yb,
                          yb * rho + 2 * p1 * xb * yb + p2 * (r2 + 2 * yb * yb));
  if (d_calibration) {
    auto& j = *d_calibration;
    const double rho_r2 = k1 + r2 * (2 * k2 + 3 * r2 * k3);  // d rho / d r2
    // d(dx, dy)/d(xb, yb)
    const double dx_xb = rho + 2 * xb * xb * rho_r2 + 6 * p1 * xb + 2 * p2 * yb;
    const double dx_yb = 2 * xb * yb * rho_r2 + 2 * p1 * yb + 2 * p2 * xb;
    const double dy_xb = 2 * xb * yb * rho_r2 + 2 * p1 * yb + 2 * p2 * xb;
    const double dy_yb = rho + 2 * yb * yb * rho_r2 + 2 * p1 * xb + 6 * p2 * yb;
    j.col(0).setZero();
    j.col(1) << -dx_xb, -dy_xb;
    j.col(2) << -dx_yb, -dy_yb;
    j.col(3) << xb * r2, yb * r2;
    j.col(4) << xb * r2 * r2, yb * r2 * r2;
    j.col(5) << xb * r2 * r2 * r2, yb * r2 * r2 * r2;
    j.col(6) << r2 + 2 * xb * xb, 2 * xb * yb;
    j.col(7) << 2 * xb * yb, r2 + 2 * yb * yb;
  }
  return d;
}

Eigen::Vector2d EbnerCalibration::correction(const Block& calibration, const Eigen::Vector2d& xy_m,
                                             Eigen::Matrix<double, 2, kSize>* d_calibration) const {
  const double x = xy_m(0) - calibration(1);
  const double y = xy_m(1) - calibration(2);
  const auto b = [&](int i) { return calibration(2 + i); };  // b(1) .. b(12)
  const double big_b = 2 * base_m * base_m / 3;
  const double qx = x * x - big_b;  // x^2 - B
  const double qy = y * y - big_b;  // y^2 - B
  // Basis functions of dx and dy, one per parameter b1..b12.
  Eigen::Matrix<double, 2, 12> basis;
  basis << x, y, -(2 * x * x - 2 * big_b), x * y, qy, 0, x * qy, 0, y * qx, 0, qx * qy, 0,  //
      -y, x, x * y, -(2 * y * y - 2 * big_b), 0, qx, 0, y * qx, 0, x * qy, 0, qx * qy;
  const Eigen::Vector2d d = basis * calibration.tail<12>();
  if (d_calibration) {
    auto& j = *d_calibration;
    const double dx_x =
        b(1) - 4 * b(3) * x + b(4) * y + b(7) * qy + 2 * b(9) * x * y + 2 * b(11) * x * qy;
    const double dx_y =
        b(2) + b(4) * x + 2 * b(5) * y + 2 * b(7) * x * y + b(9) * qx + 2 * b(11) * y * qx;
    const double dy_x =
        b(2) + b(3) * y + 2 * b(6) * x + 2 * b(8) * x * y + b(10) * qy + 2 * b(12) * x * qy;
    const double dy_y =
        -b(1) + b(3) * x - 4 * b(4) * y + b(8) * qx + 2 * b(10) * x * y + 2 * b(12) * y * qx;
    j.col(0).setZero();
    j.col(1) << -dx_x, -dy_x;
    j.col(2) << -dx_y, -dy_y;
    j.rightCols<12>() = basis;
  }
  return d;
}

template <class Calibration>
Eigen::Vector3d image_vector(const Calibration& model,
                             const typename Calibration::Block& calibration,
                             const Eigen::Vector2d& xy_m,
                             Eigen::Matrix<double, 3, Calibration::kSize>* d_calibration) {
  Eigen::Matrix<double, 2, Calibration::kSize> d_correction;
  const Eigen::Vector2d d =
      model.correction(calibration, xy_m, d_calibration ? &d_correction : nullptr);
  if (d_calibration) {
    auto& j = *d_calibration;
    j.template topRows<2>() = -d_correction;
    j(0, 1) -= 1;
    j(1, 2) -= 1;
    j.row(2).setZero();
    j(2, 0) = -1;
  }
  return {xy_m(0) - calibration(1) - d(0), xy_m(1) - calibration(2) - d(1), -calibration(0)};
}

template Eigen::Vector3d image_vector<BrownCalibration>(
    const BrownCalibration&, const BrownCalibration::Block&, const Eigen::Vector2d&,
    Eigen::Matrix<double, 3, BrownCalibration::kSize>*);
template Eigen::Vector3d image_vector<EbnerCalibration>(
    const EbnerCalibration&, const EbnerCalibration::Block&, const Eigen::Vector2d&,
    Eigen::Matrix<double, 3, EbnerCalibration::kSize>*);

}  // namespace alidade::models
