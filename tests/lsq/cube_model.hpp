// Test support: a one-unknown observation model whose steps are easy to
// reason about. One observation l of a^3: residual a^3 - l, Jacobian 3 a^2.
// Started near a = 0 the Gauss-Newton step -(a^3 - l) / (3 a^2) overshoots by
// orders of magnitude. cube_problem(start, observed) is the problem of one
// unknown a (started at `start`) with one observation of sigma 1 per value.
#pragma once

#include "alidade/lsq/observation_model.hpp"
#include "alidade/lsq/problem.hpp"

#include <initializer_list>
#include <memory>
#include <string>
#include <vector>

namespace alidade::testing {

class CubeModel final : public lsq::SizedObservationModel<1, 1, 1> {
 public:
  std::string kind() const override { return "cube"; }
  bool evaluate(const double* data, const double* const* blocks, double* residual,
                double* const* jacobians) const override {
    const double a = blocks[0][0];
    residual[0] = a * a * a - data[0];
    if (jacobians && jacobians[0]) jacobians[0][0] = 3 * a * a;
    return true;
  }
};

inline lsq::Problem cube_problem(double start, const std::vector<double>& observed) {
  lsq::Problem problem;
  const auto names =
      std::make_shared<const std::vector<std::string>>(std::vector<std::string>{"a"});
  const double value[1] = {start};
  const lsq::BlockId a = problem.add_block("cube", names, value);
  const lsq::ModelId model = problem.add_model(std::make_shared<CubeModel>());
  const lsq::GroupId group = problem.add_group("cube");
  for (const double l : observed) {
    const lsq::BlockId blocks[1] = {a};
    const double data[1] = {l};
    const double sigma[1] = {1.0};
    problem.add_observation_sigmas(model, blocks, data, sigma, group);
  }
  return problem;
}

}  // namespace alidade::testing
