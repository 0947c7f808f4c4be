// One observation of an lsq::Problem as a Ceres cost function, for the
// Ceres baselines (ceres_bal, ceres_aerial): the residual is alidade's own
// ObservationModel::evaluate() whitened exactly as lsq whitens it,
//     e = W r / sqrt(f_g),   de/dx = W J / sqrt(f_g),
// W the observation's whitening (W^T W = Q_ll^-1) and f_g its group's
// variance factor, so that Ceres and alidade minimise the same v^T P v.
// Two-component residuals (image points, BAL) are whitened with fixed-size
// matrices, as alidade's assembly does.
#pragma once

#include "alidade/lsq/problem.hpp"

#include <ceres/ceres.h>

#include <Eigen/Core>

#include <cmath>

namespace alidade::bench {

class ObservationCost final : public ceres::CostFunction {
 public:
  ObservationCost(const lsq::Problem& problem, lsq::ObservationId i)
      : model_(problem.model(problem.observation(i).model)),
        data_(problem.observation_data(i).data()),
        whitening_(problem.whitening(i)),
        scale_(1 / std::sqrt(problem.variance_factor(problem.observation(i).group))) {
    set_num_residuals(model_.residual_size());
    for (int size : model_.block_sizes()) mutable_parameter_block_sizes()->push_back(size);
  }

  bool Evaluate(const double* const* parameters, double* residuals,
                double** jacobians) const override {
    return model_.residual_size() == 2 ? whiten<2>(parameters, residuals, jacobians)
                                       : whiten<Eigen::Dynamic>(parameters, residuals, jacobians);
  }

 private:
  static constexpr int kMaxResidual = 16;

  template <int M>
  bool whiten(const double* const* parameters, double* residuals, double** jacobians) const {
    const int m = model_.residual_size();
    double raw[kMaxResidual];
    if (m > kMaxResidual || !model_.evaluate(data_, parameters, raw, jacobians)) return false;
    const Eigen::Matrix<double, M, M> W = scale_ * whitening_;
    Eigen::Map<Eigen::Matrix<double, M, 1>>(residuals, m).noalias() =
        W * Eigen::Map<const Eigen::Matrix<double, M, 1>>(raw, m);
    if (jacobians) {
      const auto sizes = model_.block_sizes();
      for (size_t k = 0; k < sizes.size(); ++k) {
        if (!jacobians[k]) continue;
        using RowMajor = Eigen::Matrix<double, M, Eigen::Dynamic, Eigen::RowMajor>;
        Eigen::Map<RowMajor> J(jacobians[k], m, sizes[k]);
        J = (W * J).eval();
      }
    }
    return true;
  }

  const lsq::ObservationModel& model_;
  const double* data_;
  Eigen::Map<const Eigen::MatrixXd> whitening_;
  double scale_;
};

}  // namespace alidade::bench
