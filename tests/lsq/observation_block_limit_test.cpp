// lsq::Problem holds observations of at most kMaxObservationBlocks (16)
// parameter blocks: one of 16 is added and adjusted, one of 17 is refused
// when it is added (std::invalid_argument naming the count and the limit),
// by add_observation and add_observation_sigmas alike, in every build type
// (the suite's Release build included: the refusal is no assert).
//
// The model: one observation l of the sum of n one-parameter blocks,
// residual x_1 + ... + x_n - l, Jacobian 1 for each block.
#include "alidade/lsq/adjustment.hpp"
#include "alidade/lsq/observation_model.hpp"
#include "alidade/lsq/problem.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Core>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

using namespace alidade;

namespace {

class SumModel final : public lsq::DynamicObservationModel {
 public:
  explicit SumModel(int blocks) : DynamicObservationModel(1, std::vector<int>(blocks, 1), 1) {}
  std::string kind() const override { return "sum"; }
  bool evaluate(const double* data, const double* const* blocks, double* residual,
                double* const* jacobians) const override {
    const int n = static_cast<int>(block_sizes().size());
    residual[0] = -data[0];
    for (int k = 0; k < n; ++k) residual[0] += blocks[k][0];
    if (jacobians)
      for (int k = 0; k < n; ++k)
        if (jacobians[k]) jacobians[k][0] = 1.0;
    return true;
  }
};

// n blocks x_k = 0 with a prior x_k = k + 1 (sigma `prior_sigma`) each, and
// a model of the sum over all of them.
struct SumProblem {
  lsq::Problem problem;
  std::vector<lsq::BlockId> blocks;
  lsq::ModelId model = -1;
  lsq::GroupId group = -1;
};

SumProblem sum_problem(int n, double prior_sigma) {
  SumProblem out;
  const auto names =
      std::make_shared<const std::vector<std::string>>(std::vector<std::string>{"x"});
  const double zero[1] = {0.0};
  for (int k = 0; k < n; ++k) {
    out.blocks.push_back(out.problem.add_block("x." + std::to_string(k + 1), names, zero));
    out.problem.set_component_prior(out.blocks.back(), 0, k + 1.0, prior_sigma);
  }
  out.model = out.problem.add_model(std::make_shared<SumModel>(n));
  out.group = out.problem.add_group("sum");
  return out;
}

}  // namespace

TEST_CASE("an observation of 16 blocks is added and adjusted", "[lsq][problem]") {
  static_assert(lsq::kMaxObservationBlocks == 16);
  const int n = lsq::kMaxObservationBlocks;
  const double prior_sigma = 0.5, sigma = 0.2, observed = 140.0;
  SumProblem sum = sum_problem(n, prior_sigma);
  const double data[1] = {observed};
  const double sigmas[1] = {sigma};
  const lsq::ObservationId i =
      sum.problem.add_observation_sigmas(sum.model, sum.blocks, data, sigmas, sum.group);
  Eigen::MatrixXd covariance(1, 1);
  covariance << sigma * sigma;
  sum.problem.add_observation(sum.model, sum.blocks, data, covariance, sum.group);
  REQUIRE(sum.problem.observation_count() == 2);

  // Every block's value reaches the model: at x = 0 the residual is -l.
  double residual[1];
  REQUIRE(sum.problem.evaluate(i, residual, nullptr));
  CHECK(residual[0] == -observed);

  // Priors p_k = k + 1 (sum 136) and two observations of the sum: the
  // misclosure 140 - 136 spreads evenly, x_k = p_k + s_p^2 d / (n s_p^2 + s^2 / 2).
  lsq::Adjustment adjustment(sum.problem, lsq::SolverOptions{});
  REQUIRE(adjustment.solve().converged());
  const double misclosure = observed - 136.0;
  const double share =
      prior_sigma * prior_sigma * misclosure / (n * prior_sigma * prior_sigma + sigma * sigma / 2);
  // A linear problem: one Gauss-Newton step is exact up to rounding of
  // values of order 10.
  for (int k = 0; k < n; ++k)
    CHECK(std::abs(sum.problem.values(sum.blocks[k])[0] - (k + 1.0 + share)) <= 1e-10);
}

TEST_CASE("an observation of 17 blocks is refused when it is added", "[lsq][problem]") {
  const int n = lsq::kMaxObservationBlocks + 1;
  SumProblem sum = sum_problem(n, 0.5);
  const double data[1] = {140.0};
  const double sigmas[1] = {0.2};
  CHECK_THROWS_AS(
      sum.problem.add_observation_sigmas(sum.model, sum.blocks, data, sigmas, sum.group),
      std::invalid_argument);
  CHECK_THROWS_WITH(
      sum.problem.add_observation_sigmas(sum.model, sum.blocks, data, sigmas, sum.group),
      Catch::Contains("touches 17 parameter blocks") && Catch::Contains("more than 16"));
  const Eigen::MatrixXd covariance = Eigen::MatrixXd::Constant(1, 1, 0.04);
  CHECK_THROWS_AS(sum.problem.add_observation(sum.model, sum.blocks, data, covariance, sum.group),
                  std::invalid_argument);
  CHECK_THROWS_WITH(
      sum.problem.add_observation(sum.model, sum.blocks, data, covariance, sum.group),
      Catch::Contains("touches 17 parameter blocks") && Catch::Contains("more than 16"));
  CHECK(sum.problem.observation_count() == 0);
}
