// Tests of models/observations/bal_camera_observation: zero residual where the pixel is
// the projection of the point, one value worked out by hand, the analytic
// Jacobians against central differences, and the small-angle branch of the
// angle-axis rotation.
#include "alidade/models/observations/bal_camera_observation.hpp"

#include "models/jacobian_check.hpp"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

namespace {

using alidade::models::angle_axis_matrix;
using alidade::models::BalCameraObservationModel;
using alidade::models::test::check_jacobians;
using alidade::models::test::compare_jacobians;

// Rotation by Eigen's own angle-axis implementation, independent of the model's.
Eigen::Matrix3d eigen_rotation(const Eigen::Vector3d& w) {
  const double t = w.norm();
  if (t == 0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(t, w / t).toRotationMatrix();
}

Eigen::Vector2d residual(const std::vector<double>& camera, const std::vector<double>& point,
                         const Eigen::Vector2d& observed) {
  const BalCameraObservationModel model;
  const double* blocks[] = {camera.data(), point.data()};
  Eigen::Vector2d r;
  REQUIRE(model.evaluate(observed.data(), blocks, r.data(), nullptr));
  return r;
}

// A camera about 10 units from the point, typical of the BAL files.
const std::vector<double> kCamera = {0.3, -0.2, 0.1, 0.4, -0.3, -9.0, 800.0, -0.05, 0.002};
const std::vector<double> kPoint = {1.2, -0.7, 0.9};

}  // namespace

TEST_CASE("bal camera: zero residual at the projection of the point") {
  const Eigen::Map<const Eigen::Vector3d> w(kCamera.data()), t(kCamera.data() + 3);
  const Eigen::Vector3d P = eigen_rotation(w) * Eigen::Vector3d(kPoint.data()) + t;
  REQUIRE(P.z() < 0);
  const Eigen::Vector2d p = -P.head<2>() / P.z();
  const double r2 = p.squaredNorm();
  const Eigen::Vector2d pixel = kCamera[6] * (1 + kCamera[7] * r2 + kCamera[8] * r2 * r2) * p;
  // |pixel| ~ 100: rounding of the two implementations stays below 1e-11 pixels.
  CHECK(residual(kCamera, kPoint, pixel).cwiseAbs().maxCoeff() < 1e-11);
}

TEST_CASE("bal camera: one value worked out by hand") {
  // w = (0, 0, pi/2) turns (1, 2, -5) into (-2, 1, -5); with t = (0.5, 0, -5),
  // P = (-1.5, 1, -10), p = (-0.15, 0.1), |p|^2 = 0.0325,
  // 1 + 0.1 * 0.0325 + 0.01 * 0.0325^2 = 1.0032605625, times f = 1000:
  // pixel = (-150.489084375, 100.32605625).
  const std::vector<double> camera = {0, 0, M_PI / 2, 0.5, 0, -5, 1000, 0.1, 0.01};
  const Eigen::Vector2d r = residual(camera, {1, 2, -5}, Eigen::Vector2d(-150, 100));
  CHECK(r.x() == Approx(-0.489084375).margin(1e-10));
  CHECK(r.y() == Approx(0.32605625).margin(1e-10));
}

TEST_CASE("bal camera: undefined in the plane of the projection centre") {
  const BalCameraObservationModel model;
  const std::vector<double> camera = {0, 0, 0, 0, 0, 0, 1000, 0, 0};
  const std::vector<double> point = {1, 2, 0};
  const double* blocks[] = {camera.data(), point.data()};
  const double observed[] = {0, 0};
  double r[2];
  CHECK_FALSE(model.evaluate(observed, blocks, r, nullptr));
}

TEST_CASE("bal camera: Jacobians against central differences") {
  // Steps h: 1e-5 for the angles, translations and coordinates (scale 1..10),
  // 1e-3 for f (~1000) and 1e-5 for k1, k2 (the residual is linear in f, k1
  // and k2, so only rounding remains there). Truncation h^2/6 |r'''| with
  // |r'''| up to ~1e4 pixels per unit^3 is below 2e-7; rounding
  // eps |r| / h with |r| ~ 100 pixels is below 3e-9. Entries reach ~100
  // pixels per unit, so 1e-6 is a relative agreement of 1e-8.
  const BalCameraObservationModel model;
  const std::vector<double> h_camera = {1e-5, 1e-5, 1e-5, 1e-5, 1e-5, 1e-5, 1e-3, 1e-5, 1e-5};
  const auto c =
      compare_jacobians(model, {30.0, -20.0}, {kCamera, kPoint}, {h_camera, {1e-5, 1e-5, 1e-5}});
  check_jacobians(c, {1e-6, 1e-6});
}

TEST_CASE("bal camera: Jacobians across the small-angle branch") {
  // Central differences of step 1e-5 about |w| <= 1e-9 straddle w = 0 and
  // the series branch (|w| < 1e-4) as well as the closed form; same
  // tolerance argument as above.
  const BalCameraObservationModel model;
  const std::vector<double> h_camera = {1e-5, 1e-5, 1e-5, 1e-5, 1e-5, 1e-5, 1e-3, 1e-5, 1e-5};
  for (const double scale : {0.0, 1e-9, 3e-5, 2e-4}) {
    INFO("|w| ~ " << scale);
    std::vector<double> camera = kCamera;
    camera[0] = scale, camera[1] = -2 * scale, camera[2] = 0.5 * scale;
    const auto c =
        compare_jacobians(model, {30.0, -20.0}, {camera, kPoint}, {h_camera, {1e-5, 1e-5, 1e-5}});
    check_jacobians(c, {1e-6, 1e-6});
  }
}

TEST_CASE("bal camera: the rotation and its right Jacobian on both sides of the series branch") {
  // Series (t < 1e-4) and closed form agree with Eigen's rotation to rounding;
  // J(w) is checked through R(w + d) ~ R(w) exp([J d]x) with d = 1e-7 in each
  // axis: the second-order remainder is |d|^2 ~ 1e-14, so 1e-12 is ample.
  for (const double t : {0.0, 1e-12, 0.99e-4, 1.01e-4, 0.5, 3.0}) {
    INFO("t = " << t);
    const Eigen::Vector3d axis = Eigen::Vector3d(1, -2, 0.5).normalized();
    const Eigen::Vector3d w = t * axis;
    Eigen::Matrix3d J;
    const Eigen::Matrix3d R = angle_axis_matrix(w, &J);
    CHECK((R - eigen_rotation(w)).cwiseAbs().maxCoeff() < 1e-15);
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d d = 1e-7 * Eigen::Vector3d::Unit(k);
      const Eigen::Matrix3d predicted = R * eigen_rotation(J * d);
      CHECK((angle_axis_matrix(w + d, nullptr) - predicted).cwiseAbs().maxCoeff() < 1e-12);
    }
  }
}

// The model remembers each camera's rotation per thread by the address of its
// block: a block whose angles change in place must give what a fresh block
// with the new angles gives, residuals and Jacobians alike.
TEST_CASE("bal camera: a camera changed in place is not answered from the remembered rotation") {
  const BalCameraObservationModel model;
  const Eigen::Vector2d observed(12.0, -7.0);
  std::vector<double> camera = kCamera;
  std::vector<double> changed = kCamera;
  changed[0] += 1e-9;  // one ulp-scale change is enough to count as different angles
  changed[2] -= 0.25;
  const auto evaluate = [&](const std::vector<double>& c, Eigen::Vector2d& r,
                            Eigen::Matrix<double, 2, 12>& J) {
    double jc[18], jp[6];
    double* jacobians[] = {jc, jp};
    const double* blocks[] = {c.data(), kPoint.data()};
    REQUIRE(model.evaluate(observed.data(), blocks, r.data(), jacobians));
    for (int row = 0; row < 2; ++row) {
      for (int k = 0; k < 9; ++k) J(row, k) = jc[row * 9 + k];
      for (int k = 0; k < 3; ++k) J(row, 9 + k) = jp[row * 3 + k];
    }
  };
  Eigen::Vector2d r_before, r_in_place, r_fresh;
  Eigen::Matrix<double, 2, 12> J_before, J_in_place, J_fresh;
  evaluate(camera, r_before, J_before);
  const Eigen::Vector2d cost_before = residual(camera, kPoint, observed);
  camera = changed;  // the same storage: std::vector assignment of equal size keeps it
  evaluate(camera, r_in_place, J_in_place);
  evaluate(std::vector<double>(changed), r_fresh, J_fresh);
  CHECK(r_in_place != r_before);
  CHECK(r_in_place == r_fresh);
  CHECK(J_in_place == J_fresh);
  CHECK(residual(camera, kPoint, observed) == residual(changed, kPoint, observed));
  CHECK(residual(camera, kPoint, observed) != cost_before);
}
