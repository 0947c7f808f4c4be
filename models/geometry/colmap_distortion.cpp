// COLMAP's lens distortion and the Brown fits (colmap_distortion.hpp).
#include "alidade/models/geometry/colmap_distortion.hpp"

#include "alidade/models/geometry/camera.hpp"

#include <Eigen/QR>

#include <algorithm>
#include <cmath>

namespace alidade::models {
namespace {

Eigen::Vector2d flip_y(const Eigen::Vector2d& p) {
  return {p.x(), -p.y()};
}

BrownCalibration::Block normalised_block(const BrownNormalised& brown) {
  BrownCalibration::Block block;
  block << 1, 0, 0, brown.k1, brown.k2, brown.k3, brown.p1, brown.p2;
  return block;
}

// d(colmap_distort(ideal) - ideal) / d(k1, k2, p1, p2): the distortion is linear in them.
Eigen::Matrix<double, 2, 4> colmap_distortion_basis(const Eigen::Vector2d& ideal) {
  const double u = ideal.x(), v = ideal.y(), r2 = u * u + v * v;
  Eigen::Matrix<double, 2, 4> basis;
  basis << u * r2, u * r2 * r2, 2 * u * v, r2 + 2 * u * u,  //
      v * r2, v * r2 * r2, r2 + 2 * v * v, 2 * u * v;
  return basis;
}

// Solves the stacked 2-row equations basis_i x = target_i in the least-squares sense.
template <int N>
Eigen::Matrix<double, N, 1> least_squares(const std::vector<Eigen::Matrix<double, 2, N>>& basis,
                                          const std::vector<Eigen::Vector2d>& target) {
  Eigen::Matrix<double, Eigen::Dynamic, N> a(2 * basis.size(), N);
  Eigen::VectorXd b(2 * basis.size());
  for (size_t i = 0; i < basis.size(); ++i) {
    a.template middleRows<2>(2 * static_cast<Eigen::Index>(i)) = basis[i];
    b.segment<2>(2 * static_cast<Eigen::Index>(i)) = target[i];
  }
  return a.colPivHouseholderQr().solve(b);
}

DistortionFit misfit(const std::vector<Eigen::Vector2d>& residuals) {
  DistortionFit fit;
  double sum = 0;
  for (const Eigen::Vector2d& r : residuals) {
    sum += r.squaredNorm();
    fit.largest = std::max(fit.largest, r.norm());
  }
  fit.rms = residuals.empty() ? 0 : std::sqrt(sum / static_cast<double>(residuals.size()));
  return fit;
}

}  // namespace

Eigen::Vector2d colmap_distort(const ColmapDistortion& d, const Eigen::Vector2d& ideal) {
  return ideal + colmap_distortion_basis(ideal) * Eigen::Vector4d(d.k1, d.k2, d.p1, d.p2);
}

std::optional<Eigen::Vector2d> colmap_undistort(const ColmapDistortion& distortion,
                                                const Eigen::Vector2d& measured) {
  Eigen::Vector2d ideal = measured;
  for (int iteration = 0; iteration < 200; ++iteration) {
    const Eigen::Vector2d next = ideal + measured - colmap_distort(distortion, ideal);
    const double step = (next - ideal).norm();
    ideal = next;
    if (!std::isfinite(step)) return std::nullopt;
    if (step < 1e-14 * std::max(1.0, measured.norm())) return ideal;
  }
  return std::nullopt;
}

Eigen::Vector2d brown_correction(const BrownNormalised& brown, const Eigen::Vector2d& measured) {
  return BrownCalibration{}.correction(normalised_block(brown), measured, nullptr);
}

std::optional<BrownFromColmap> brown_from_colmap(const ColmapDistortion& distortion,
                                                 const std::vector<Eigen::Vector2d>& grid_down,
                                                 bool tangential) {
  std::vector<Eigen::Matrix<double, 2, 5>> basis;
  std::vector<Eigen::Vector2d> target, measured_up;
  const BrownNormalised zero;
  for (const Eigen::Vector2d& measured : grid_down) {
    const std::optional<Eigen::Vector2d> ideal = colmap_undistort(distortion, measured);
    if (!ideal) return std::nullopt;
    Eigen::Matrix<double, 2, BrownCalibration::kSize> d_block;
    BrownCalibration{}.correction(normalised_block(zero), flip_y(measured), &d_block);
    basis.push_back(d_block.rightCols<5>());
    if (!tangential) basis.back().rightCols<2>().setZero();
    target.push_back(flip_y(measured) - flip_y(*ideal));
    measured_up.push_back(flip_y(measured));
  }
  const Eigen::Matrix<double, 5, 1> x = least_squares<5>(basis, target);
  BrownFromColmap out;
  out.brown = {x[0], x[1], x[2], tangential ? x[3] : 0, tangential ? x[4] : 0};
  std::vector<Eigen::Vector2d> residuals;
  for (size_t i = 0; i < target.size(); ++i)
    residuals.push_back(brown_correction(out.brown, measured_up[i]) - target[i]);
  out.fit = misfit(residuals);
  return out;
}

ColmapFromBrown colmap_from_brown(const BrownNormalised& brown,
                                  const std::vector<Eigen::Vector2d>& grid_down) {
  std::vector<Eigen::Matrix<double, 2, 4>> basis;
  std::vector<Eigen::Vector2d> target, ideal_down;
  for (const Eigen::Vector2d& measured : grid_down) {
    const Eigen::Vector2d ideal_up = flip_y(measured) - brown_correction(brown, flip_y(measured));
    ideal_down.push_back(flip_y(ideal_up));
    basis.push_back(colmap_distortion_basis(ideal_down.back()));
    target.push_back(measured - ideal_down.back());
  }
  const Eigen::Vector4d x = least_squares<4>(basis, target);
  ColmapFromBrown out;
  out.distortion = {x[0], x[1], x[2], x[3]};
  std::vector<Eigen::Vector2d> residuals;
  for (size_t i = 0; i < grid_down.size(); ++i)
    residuals.push_back(colmap_distort(out.distortion, ideal_down[i]) - grid_down[i]);
  out.fit = misfit(residuals);
  return out;
}

std::vector<Eigen::Vector2d> rectangle_grid(double x_min, double x_max, double y_min, double y_max,
                                            int n) {
  std::vector<Eigen::Vector2d> grid;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      grid.emplace_back(x_min + (x_max - x_min) * i / (n - 1),
                        y_min + (y_max - y_min) * j / (n - 1));
  return grid;
}

}  // namespace alidade::models
