// Central-difference check of the analytic Jacobians of any lsq::ObservationModel.
//
// For block k and component i the numeric column is
//   (r(x + h_i e_i) - r(x - h_i e_i)) / (2 h_i)
// whose error is h_i^2/6 |r'''| (truncation) plus about eps |r| / h_i
// (rounding); each test chooses h_i and states the resulting tolerance.
#pragma once

#include "alidade/lsq/observation_model.hpp"

#include <Eigen/Core>

#include <catch2/catch.hpp>

#include <vector>

namespace alidade::models::test {

struct JacobianComparison {
  std::vector<Eigen::MatrixXd> analytic;
  std::vector<Eigen::MatrixXd> numeric;

  double error(int block) const { return (analytic[block] - numeric[block]).cwiseAbs().maxCoeff(); }
};

// `blocks` holds the parameter values, `steps` one step per component.
inline JacobianComparison compare_jacobians(const lsq::ObservationModel& model,
                                            const std::vector<double>& data,
                                            std::vector<std::vector<double>> blocks,
                                            const std::vector<std::vector<double>>& steps) {
  const int m = model.residual_size();
  const auto sizes = model.block_sizes();
  REQUIRE(int(data.size()) == model.data_size());
  REQUIRE(blocks.size() == sizes.size());
  REQUIRE(steps.size() == sizes.size());
  const auto evaluate = [&](double* residual, double* const* jacobians) {
    std::vector<const double*> pointers;
    for (const auto& b : blocks) pointers.push_back(b.data());
    return model.evaluate(data.data(), pointers.data(), residual, jacobians);
  };

  JacobianComparison result;
  std::vector<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> rows;
  std::vector<double*> jacobians;
  for (int size : sizes) rows.emplace_back(m, size);
  for (auto& j : rows) jacobians.push_back(j.data());
  Eigen::VectorXd r0(m);
  REQUIRE(evaluate(r0.data(), jacobians.data()));
  for (const auto& j : rows) result.analytic.emplace_back(j);

  Eigen::VectorXd plus(m), minus(m);
  for (size_t k = 0; k < blocks.size(); ++k) {
    REQUIRE(int(blocks[k].size()) == sizes[k]);
    REQUIRE(int(steps[k].size()) == sizes[k]);
    Eigen::MatrixXd numeric(m, sizes[k]);
    for (int i = 0; i < sizes[k]; ++i) {
      const double x = blocks[k][i];
      blocks[k][i] = x + steps[k][i];
      REQUIRE(evaluate(plus.data(), nullptr));
      blocks[k][i] = x - steps[k][i];
      REQUIRE(evaluate(minus.data(), nullptr));
      blocks[k][i] = x;
      numeric.col(i) = (plus - minus) / (2 * steps[k][i]);
    }
    result.numeric.push_back(numeric);
  }
  return result;
}

// CHECKs every block's largest entry error against its tolerance.
inline void check_jacobians(const JacobianComparison& c, const std::vector<double>& tolerances) {
  REQUIRE(tolerances.size() == c.analytic.size());
  for (size_t k = 0; k < tolerances.size(); ++k) {
    INFO("block " << k << "\nanalytic\n" << c.analytic[k] << "\nnumeric\n" << c.numeric[k]);
    CHECK(c.error(int(k)) <= tolerances[k]);
  }
}

}  // namespace alidade::models::test
