// Tests of models/geometry/rotation: round trips, hand values, derivatives.
#include "alidade/models/geometry/rotation.hpp"

#include <Eigen/LU>

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace alidade::models;

namespace {
constexpr double kPi = std::numbers::pi;
}

TEST_CASE("rotation: omega-phi-kappa and roll-pitch-heading round trips", "[rotation]") {
  for (const Eigen::Vector3d& opk :
       {Eigen::Vector3d(0.1, -0.2, 0.3), Eigen::Vector3d(-3.0, 1.2, 3.1),
        Eigen::Vector3d(0.0, 0.0, -kPi / 2)}) {
    const Eigen::Matrix3d r = rotation_opk(opk);
    CHECK((r * r.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-15);
    CHECK(r.determinant() == Approx(1.0).epsilon(1e-15));
    CHECK((opk_from_rotation(r) - opk).norm() < 1e-14);
  }
  for (const Eigen::Vector3d& rph :
       {Eigen::Vector3d(0.05, -0.02, 2.5), Eigen::Vector3d(-1.0, 0.7, -3.0)}) {
    CHECK((rph_from_matrix(rotation_rph(rph)) - rph).norm() < 1e-14);
  }
  // The permutation matrices are orthogonal and their own inverses.
  CHECK((ned_from_enu() * ned_from_enu() - Eigen::Matrix3d::Identity()).norm() == 0);
  CHECK((camera_from_body_axes() * camera_from_body_axes() - Eigen::Matrix3d::Identity()).norm() ==
        0);
  // Wrapping lands in (-pi, pi] and changes an angle by a multiple of 2 pi.
  for (double a : {-7.0, -kPi, -1.0, 0.0, 2.0, kPi, 4.0, 100.0}) {
    const double w = wrap_angle(a);
    CHECK(w > -kPi);
    CHECK(w <= kPi);
    const double turns = (a - w) / (2 * kPi);
    CHECK(std::abs(turns - std::round(turns)) < 1e-12);
  }
}

TEST_CASE("rotation: hand values", "[rotation]") {
  // Rz(90 deg) turns x into y: R(0, 0, pi/2) = [0 -1 0; 1 0 0; 0 0 1].
  Eigen::Matrix3d expected;
  expected << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  CHECK((rotation_opk(Eigen::Vector3d(0, 0, kPi / 2)) - expected).norm() < 1e-15);
  // Rx(90 deg) turns y into z.
  CHECK((rotation_x(kPi / 2) * Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitZ()).norm() < 1e-15);
  // Ry(90 deg) turns z into x.
  CHECK((rotation_y(kPi / 2) * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitX()).norm() < 1e-15);
  // Multiplying out Rx Ry Rz: r13 = sin phi, r23 = -sin omega cos phi,
  // r12 = -cos phi sin kappa, r33 = cos omega cos phi.
  const Eigen::Matrix3d r = rotation_opk(Eigen::Vector3d(0.1, 0.2, 0.3));
  CHECK(r(0, 2) == Approx(std::sin(0.2)).epsilon(1e-15));
  CHECK(r(1, 2) == Approx(-std::sin(0.1) * std::cos(0.2)).epsilon(1e-15));
  CHECK(r(0, 1) == Approx(-std::cos(0.2) * std::sin(0.3)).epsilon(1e-15));
  CHECK(r(2, 2) == Approx(std::cos(0.1) * std::cos(0.2)).epsilon(1e-15));
  // Heading 90 deg: the body x axis (forward) points east, NED (0, 1, 0).
  CHECK((rotation_rph(Eigen::Vector3d(0, 0, kPi / 2)) * Eigen::Vector3d::UnitX() -
         Eigen::Vector3d::UnitY())
            .norm() < 1e-15);
  // Pitch 0.3 (nose up): forward = (cos 0.3, 0, -sin 0.3) in NED.
  CHECK((rotation_rph(Eigen::Vector3d(0, 0.3, 0)) * Eigen::Vector3d::UnitX() -
         Eigen::Vector3d(std::cos(0.3), 0, -std::sin(0.3)))
            .norm() < 1e-15);
  // ENU (E, N, U) = (1, 2, 3) is NED (2, 1, -3).
  CHECK((ned_from_enu() * Eigen::Vector3d(1, 2, 3) - Eigen::Vector3d(2, 1, -3)).norm() == 0);
  // 3 pi / 2 wraps to -pi / 2; -pi to pi (the half-open interval).
  CHECK(wrap_angle(3 * kPi / 2) == Approx(-kPi / 2).epsilon(1e-15));
  CHECK(wrap_angle(-kPi) == kPi);
  CHECK(wrap_angle(kPi) == kPi);
}

TEST_CASE("rotation: derivatives equal central differences", "[rotation]") {
  // Step h = 1e-5 rad. Every entry of R is a product of sines and cosines, so
  // its third derivative is at most 1 in magnitude: truncation h^2/6 < 2e-11;
  // rounding eps/h = 2.2e-11. Tolerance 1e-10.
  const Eigen::Vector3d opk(0.3, -0.4, 2.0);
  const double h = 1e-5;
  const auto [r, d] = rotation_opk_and_derivatives(opk);
  CHECK(r == rotation_opk(opk));  // the same products in the same order
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d step = Eigen::Vector3d::Unit(k) * h;
    const Eigen::Matrix3d numeric = (rotation_opk(opk + step) - rotation_opk(opk - step)) / (2 * h);
    INFO("angle " << k);
    CHECK((d[k] - numeric).cwiseAbs().maxCoeff() < 1e-10);
  }

  // Angles wrt matrix entries at a non-orthogonal perturbation of a rotation
  // (entries treated as independent). Step 1e-6: the third derivatives of
  // atan2 and asin here are below 10, truncation 1e-12/6 * 10 < 2e-12;
  // rounding eps/h = 2.2e-10. Tolerance 1e-9.
  Eigen::Matrix3d l = rotation_rph(Eigen::Vector3d(0.2, -0.3, 1.1));
  l(0, 1) += 0.01;
  l(2, 0) -= 0.02;
  const Eigen::Matrix<double, 3, 9> analytic = rph_wrt_matrix(l);
  const double hl = 1e-6;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      Eigen::Matrix3d plus = l, minus = l;
      plus(i, j) += hl;
      minus(i, j) -= hl;
      const Eigen::Vector3d numeric = (rph_from_matrix(plus) - rph_from_matrix(minus)) / (2 * hl);
      INFO("entry " << i << "," << j);
      CHECK((analytic.col(3 * i + j) - numeric).cwiseAbs().maxCoeff() < 1e-9);
    }
  }
}
