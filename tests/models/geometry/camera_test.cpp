// Tests of models/geometry/camera: Brown and Ebner corrections and the image vector.
#include "alidade/models/geometry/camera.hpp"

#include <catch2/catch.hpp>

using namespace alidade::models;

TEST_CASE("camera: consistent states", "[camera]") {
  // Without distortion the image vector is (x - x0, y - y0, -c).
  BrownCalibration::Block brown;
  brown << 0.1535, 1e-4, -2e-4, 0, 0, 0, 0, 0;
  const Eigen::Vector2d xy(0.05, -0.03);
  const Eigen::Vector3d v = image_vector(BrownCalibration{}, brown, xy, nullptr);
  CHECK((v - Eigen::Vector3d(0.0499, -0.0298, -0.1535)).norm() < 1e-17);
  // A pure radial distortion displaces along the radius: dx/xb = dy/yb.
  brown(3) = 2.0;
  const Eigen::Vector2d d = BrownCalibration{}.correction(brown, xy, nullptr);
  CHECK(d(0) / 0.0499 == Approx(d(1) / -0.0298).epsilon(1e-14));
  // Ebner's 12 functions are orthogonal over the 3 x 3 Gruber grid of spacing b
  // (sum over the grid of dx_i dx_j + dy_i dy_j is zero for i != j).
  const EbnerCalibration ebner{0.09};
  Eigen::Matrix<double, 12, 12> gram = Eigen::Matrix<double, 12, 12>::Zero();
  EbnerCalibration::Block e = EbnerCalibration::Block::Zero();
  Eigen::Matrix<double, 2, 15> j;
  for (double x : {-0.09, 0.0, 0.09}) {
    for (double y : {-0.09, 0.0, 0.09}) {
      ebner.correction(e, Eigen::Vector2d(x, y), &j);
      gram += j.rightCols<12>().transpose() * j.rightCols<12>();
    }
  }
  // Correlation form: rounding leaves off-diagonal entries of a few eps.
  const Eigen::VectorXd scale = gram.diagonal().cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd correlation = scale.asDiagonal() * gram * scale.asDiagonal();
  CHECK((correlation - Eigen::MatrixXd::Identity(12, 12)).cwiseAbs().maxCoeff() < 1e-14);
}

TEST_CASE("camera: hand values", "[camera]") {
  // Brown: x = 0.011, y = 0.019, x0 = 0.001, y0 = -0.001 -> xb = 0.01, yb = 0.02,
  // r2 = 5e-4. k1 = 10, k2 = 1000, k3 = 0: rho = 10*5e-4 + 1000*2.5e-7 = 5.25e-3.
  // p1 = 1e-3, p2 = -2e-3:
  //   dx = 0.01*5.25e-3 + 1e-3*(5e-4 + 2e-4) + 2*(-2e-3)*2e-4
  //      = 5.25e-5 + 7e-7 - 8e-7 = 5.24e-5
  //   dy = 0.02*5.25e-3 + 2*1e-3*2e-4 + (-2e-3)*(5e-4 + 8e-4)
  //      = 1.05e-4 + 4e-7 - 2.6e-6 = 1.028e-4
  BrownCalibration::Block brown;
  brown << 0.15, 0.001, -0.001, 10, 1000, 0, 1e-3, -2e-3;
  const Eigen::Vector2d xy(0.011, 0.019);
  const Eigen::Vector2d d = BrownCalibration{}.correction(brown, xy, nullptr);
  CHECK(d(0) == Approx(5.24e-5).epsilon(1e-12));
  CHECK(d(1) == Approx(1.028e-4).epsilon(1e-12));
  // Image vector = (0.01 - 5.24e-5, 0.02 - 1.028e-4, -0.15).
  const Eigen::Vector3d v = image_vector(BrownCalibration{}, brown, xy, nullptr);
  CHECK((v - Eigen::Vector3d(0.0099476, 0.0198972, -0.15)).norm() < 1e-15);

  // Ebner, b = 0.09 (B = 2 b^2/3 = 5.4e-3), at xb = 0.03, yb = -0.06 (x0 = y0 = 0):
  //   b1 = 1e-3: dx = 1e-3*0.03 = 3e-5, dy = -1e-3*(-0.06) = 6e-5
  //   b5 = 2e-3: dx += 2e-3*(0.0036 - 0.0054) = -3.6e-6
  //   b12 = 0.5: dy += 0.5*(0.0009 - 0.0054)*(0.0036 - 0.0054) = 0.5*8.1e-6 = 4.05e-6
  // -> dx = 2.64e-5, dy = 6.405e-5.
  EbnerCalibration::Block e = EbnerCalibration::Block::Zero();
  e(0) = 0.15;
  e(3 + 0) = 1e-3;  // b1
  e(3 + 4) = 2e-3;  // b5
  e(3 + 11) = 0.5;  // b12
  const Eigen::Vector2d de =
      EbnerCalibration{0.09}.correction(e, Eigen::Vector2d(0.03, -0.06), nullptr);
  CHECK(de(0) == Approx(2.64e-5).epsilon(1e-12));
  CHECK(de(1) == Approx(6.405e-5).epsilon(1e-12));
}

namespace {

// Central differences of the image vector wrt the calibration block.
template <class Calibration>
Eigen::Matrix<double, 3, Calibration::kSize> numeric_image_vector_jacobian(
    const Calibration& model, const typename Calibration::Block& block, const Eigen::Vector2d& xy,
    const typename Calibration::Block& steps) {
  Eigen::Matrix<double, 3, Calibration::kSize> j;
  for (int i = 0; i < Calibration::kSize; ++i) {
    typename Calibration::Block plus = block, minus = block;
    plus(i) += steps(i);
    minus(i) -= steps(i);
    j.col(i) = (image_vector(model, plus, xy, nullptr) - image_vector(model, minus, xy, nullptr)) /
               (2 * steps(i));
  }
  return j;
}

}  // namespace

TEST_CASE("camera: Jacobians equal central differences", "[camera]") {
  const Eigen::Vector2d xy(0.071, -0.052);
  // Brown, realistic magnitudes: k1 = 5 m^-2, k2 = -300 m^-4, k3 = 2e4 m^-6,
  // p1, p2 ~ 1e-4 m^-1. v is linear in c and k1..p2, so their central
  // differences carry rounding only: eps |v| / h = 2.2e-16 * 0.15 / h, with
  // h = 1e-3 m for c (3e-14), 1e-2, 1, 100 for k1, k2, k3 (entries r2^n
  // xb ~ 8e-4, 6e-6, 5e-8; rounding 3e-15, 3e-17, 3e-19), 1e-5 for p1, p2
  // (3e-12). x0 and y0 (h = 1e-5 m) enter polynomially of degree 7 with
  // third derivatives below 1e3: truncation 1e-10/6 * 1e3 = 2e-8 relative to
  // entries of about 1. Tolerance 1e-10 everywhere but x0, y0: 3e-8.
  BrownCalibration::Block brown;
  brown << 0.1535, 2e-4, -1e-4, 5, -300, 2e4, 1e-4, -2e-4;
  BrownCalibration::Block brown_steps;
  brown_steps << 1e-3, 1e-5, 1e-5, 1e-2, 1, 100, 1e-5, 1e-5;
  Eigen::Matrix<double, 3, 8> analytic;
  image_vector(BrownCalibration{}, brown, xy, &analytic);
  const Eigen::Matrix<double, 3, 8> numeric =
      numeric_image_vector_jacobian(BrownCalibration{}, brown, xy, brown_steps);
  INFO("analytic\n" << analytic << "\nnumeric\n" << numeric);
  CHECK((analytic - numeric).leftCols<1>().cwiseAbs().maxCoeff() < 1e-10);
  CHECK((analytic - numeric).middleCols<2>(1).cwiseAbs().maxCoeff() < 3e-8);
  CHECK((analytic - numeric).rightCols<5>().cwiseAbs().maxCoeff() < 1e-10);

  // Ebner with b = 0.09 m, parameters ~1e-5 m (b1, b2 dimensionless ~1e-4,
  // higher terms scaled by 1/b^n so each correction is ~1e-5 m). Linear in
  // b1..b12 (h = 1e-3 of unit scale: rounding only, < 1e-13); x0, y0 of
  // degree 4 with tiny third derivatives (< 10): truncation 1e-10/6*10 = 2e-10.
  // Tolerance 1e-9.
  EbnerCalibration::Block e;
  e << 0.1535, 2e-4, -1e-4, 1e-4, -2e-4, 1e-3, -2e-3, 1e-3, 2e-3, 1e-2, -2e-2, 3e-2, -1e-2, 0.1,
      -0.2;
  EbnerCalibration::Block e_steps = EbnerCalibration::Block::Constant(1e-3);
  e_steps(1) = e_steps(2) = 1e-5;
  const EbnerCalibration ebner{0.09};
  Eigen::Matrix<double, 3, 15> analytic_e;
  image_vector(ebner, e, xy, &analytic_e);
  const Eigen::Matrix<double, 3, 15> numeric_e =
      numeric_image_vector_jacobian(ebner, e, xy, e_steps);
  INFO("analytic\n" << analytic_e << "\nnumeric\n" << numeric_e);
  CHECK((analytic_e - numeric_e).cwiseAbs().maxCoeff() < 1e-9);
}
