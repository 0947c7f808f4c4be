// A synthetic bundle problem for engine tests: pinhole cameras with a shared
// focal length looking down on a field of points.
//
// Camera block (6): projection centre C (3) and omega, phi, kappa with
// R = Rx(omega) Ry(phi) Rz(kappa) (camera -> object). Point block (3): X.
// Focal block (1): f. Camera coordinates P = R^T (X - C); the image point
// is (u, v) = f (P_x, P_y) / P_z; residual = computed - observed, image units.
#pragma once

#include "alidade/lsq/problem.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

namespace alidade::testing {

inline Eigen::Matrix3d rotation_opk(double om, double ph, double ka, int derivative = -1) {
  // derivative: -1 none, 0 d/d omega, 1 d/d phi, 2 d/d kappa
  auto rx = [](double a, bool d) {
    Eigen::Matrix3d m;
    const double c = std::cos(a), s = std::sin(a);
    if (d)
      m << 0, 0, 0, 0, -s, -c, 0, c, -s;
    else
      m << 1, 0, 0, 0, c, -s, 0, s, c;
    return m;
  };
  auto ry = [](double a, bool d) {
    Eigen::Matrix3d m;
    const double c = std::cos(a), s = std::sin(a);
    if (d)
      m << -s, 0, c, 0, 0, 0, -c, 0, -s;
    else
      m << c, 0, s, 0, 1, 0, -s, 0, c;
    return m;
  };
  auto rz = [](double a, bool d) {
    Eigen::Matrix3d m;
    const double c = std::cos(a), s = std::sin(a);
    if (d)
      m << -s, -c, 0, c, -s, 0, 0, 0, 0;
    else
      m << c, -s, 0, s, c, 0, 0, 0, 1;
    return m;
  };
  return rx(om, derivative == 0) * ry(ph, derivative == 1) * rz(ka, derivative == 2);
}

class PinholeModel final : public lsq::SizedObservationModel<2, 2, 6, 3, 1> {
 public:
  std::string kind() const override { return "pinhole"; }
  bool evaluate(const double* data, const double* const* blocks, double* residual,
                double* const* jacobians) const override {
    const Eigen::Map<const Eigen::Vector3d> C(blocks[0]);
    const double* a = blocks[0] + 3;
    const Eigen::Map<const Eigen::Vector3d> X(blocks[1]);
    const double f = blocks[2][0];
    const Eigen::Matrix3d R = rotation_opk(a[0], a[1], a[2]);
    const Eigen::Vector3d d = X - C;
    const Eigen::Vector3d P = R.transpose() * d;
    if (P.z() <= 0) return false;
    residual[0] = f * P.x() / P.z() - data[0];
    residual[1] = f * P.y() / P.z() - data[1];
    if (jacobians == nullptr) return true;
    Eigen::Matrix<double, 2, 3> dproj;
    dproj << f / P.z(), 0, -f * P.x() / (P.z() * P.z()), 0, f / P.z(), -f * P.y() / (P.z() * P.z());
    if (jacobians[0]) {
      Jacobian<0> J(jacobians[0]);
      J.leftCols<3>() = -dproj * R.transpose();
      for (int k = 0; k < 3; ++k)
        J.col(3 + k) = dproj * rotation_opk(a[0], a[1], a[2], k).transpose() * d;
    }
    if (jacobians[1]) Jacobian<1>{jacobians[1]} = dproj * R.transpose();
    if (jacobians[2]) {
      jacobians[2][0] = P.x() / P.z();
      jacobians[2][1] = P.y() / P.z();
    }
    return true;
  }
};

struct PinholeBundle {
  lsq::Problem problem;
  std::vector<lsq::BlockId> cameras, points;
  lsq::BlockId focal = -1;
  std::vector<Eigen::Matrix<double, 6, 1>> true_cameras;
  std::vector<Eigen::Vector3d> true_points;
};

struct PinholeBundleSpec {
  int strips = 2;
  int cameras_per_strip = 4;
  int points_x = 8, points_y = 5;
  double image_sigma = 0.5;  // image units
  bool datum = true;         // control priors on corner points
  unsigned seed = 1;
  double perturbation = 1.0;  // scale of the error of the initial values
};

inline PinholeBundle make_pinhole_bundle(const PinholeBundleSpec& spec) {
  PinholeBundle bundle;
  auto& problem = bundle.problem;
  std::mt19937 rng(spec.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  static const auto camera_names = std::make_shared<const std::vector<std::string>>(
      std::vector<std::string>{"X", "Y", "Z", "omega", "phi", "kappa"});
  static const auto point_names =
      std::make_shared<const std::vector<std::string>>(std::vector<std::string>{"X", "Y", "Z"});
  static const auto focal_names =
      std::make_shared<const std::vector<std::string>>(std::vector<std::string>{"f"});
  const double f_true = 1000.0;
  const double f0 = f_true + 5.0 * spec.perturbation;
  bundle.focal = problem.add_block("camera.f", focal_names, std::vector<double>{f0});

  // Camera looking down: R = Rx(pi) flips z so the camera's +z axis points to the ground.
  for (int s = 0; s < spec.strips; ++s)
    for (int k = 0; k < spec.cameras_per_strip; ++k) {
      Eigen::Matrix<double, 6, 1> truth;
      truth << 20.0 * k, 30.0 * s, 100.0 + 2 * (s % 2), M_PI + 0.01 * (k % 3),
          0.02 * (s % 2) - 0.01, 0.03 * (k % 4);
      bundle.true_cameras.push_back(truth);
      Eigen::Matrix<double, 6, 1> start = truth;
      for (int c = 0; c < 3; ++c) start[c] += 1.0 * spec.perturbation * gauss(rng);
      for (int c = 3; c < 6; ++c) start[c] += 0.01 * spec.perturbation * gauss(rng);
      bundle.cameras.push_back(
          problem.add_block("photo." + std::to_string(bundle.cameras.size()), camera_names,
                            std::vector<double>(start.data(), start.data() + 6)));
    }
  for (int i = 0; i < spec.points_x; ++i)
    for (int j = 0; j < spec.points_y; ++j) {
      const Eigen::Vector3d truth(-10.0 + 12.0 * i, -10.0 + 12.0 * j, 15.0 * std::sin(i + 2.0 * j));
      bundle.true_points.push_back(truth);
      Eigen::Vector3d start = truth;
      for (int c = 0; c < 3; ++c) start[c] += 0.5 * spec.perturbation * gauss(rng);
      bundle.points.push_back(problem.add_block("point." + std::to_string(bundle.points.size()),
                                                point_names,
                                                std::vector<double>(start.data(), start.data() + 3),
                                                /*eliminate=*/true));
    }
  if (spec.datum) {
    const int corners[] = {0, spec.points_y - 1, (spec.points_x - 1) * spec.points_y,
                           spec.points_x * spec.points_y - 1};
    for (int p : corners)
      for (int c = 0; c < 3; ++c)
        problem.set_component_prior(bundle.points[p], c, bundle.true_points[p][c], 0.01);
  }

  const auto model = problem.add_model(std::make_shared<PinholeModel>());
  const auto group = problem.add_group("image");
  PinholeModel pinhole;
  for (size_t c = 0; c < bundle.cameras.size(); ++c)
    for (size_t p = 0; p < bundle.points.size(); ++p) {
      const auto& cam = bundle.true_cameras[c];
      const Eigen::Vector3d P = rotation_opk(cam[3], cam[4], cam[5]).transpose() *
                                (bundle.true_points[p] - cam.head<3>());
      const double u = f_true * P.x() / P.z(), v = f_true * P.y() / P.z();
      if (std::abs(u) > 450 || std::abs(v) > 450) continue;
      const double data[2] = {u + spec.image_sigma * gauss(rng), v + spec.image_sigma * gauss(rng)};
      const lsq::BlockId blocks[3] = {bundle.cameras[c], bundle.points[p], bundle.focal};
      const double sigmas[2] = {spec.image_sigma, spec.image_sigma};
      problem.add_observation_sigmas(model, blocks, data, sigmas, group);
    }
  return bundle;
}

}  // namespace alidade::testing
