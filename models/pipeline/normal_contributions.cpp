// Contributions to one normal-equation diagonal element (see normal_contributions.hpp).
#include "alidade/models/pipeline/normal_contributions.hpp"

#include "alidade/models/input_error.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <stdexcept>

namespace alidade::models {
namespace {

struct Component {
  lsq::BlockId block = -1;
  int index = -1;
};

Component find_component(const lsq::Problem& problem, const std::string& name,
                         const std::string& file) {
  for (lsq::BlockId b = 0; b < problem.block_count(); ++b)
    for (int c = 0; c < problem.block_size(b); ++c)
      if (problem.component_name(b, c) == name) {
        if (problem.state(b, c) == lsq::ComponentState::fixed)
          throw InputError({file, 0}, "the parameter is fixed in this adjustment", name);
        return {b, c};
      }
  throw InputError({file, 0}, "no parameter of that name in the project's adjustment", name);
}

// a^T P a of observation i for its column of `component`; 0 when it does not touch it.
double information(const lsq::Problem& problem, lsq::ObservationId i, Component component) {
  const auto blocks = problem.observation_blocks(i);
  const auto at = std::find(blocks.begin(), blocks.end(), component.block);
  if (at == blocks.end()) return 0;
  const int m = problem.residual_size(i);
  std::vector<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> jacobians;
  std::vector<double*> pointers;
  for (const lsq::BlockId b : blocks) jacobians.emplace_back(m, problem.block_size(b));
  for (auto& jacobian : jacobians) pointers.push_back(jacobian.data());
  Eigen::VectorXd residual(m);
  if (!problem.evaluate(i, residual.data(), pointers.data()))
    throw std::runtime_error("an observation model is undefined at the adjusted state");
  const Eigen::VectorXd a =
      jacobians[static_cast<std::size_t>(at - blocks.begin())].col(component.index);
  const double factor = problem.variance_factor(problem.observation(i).group);
  // whitening() includes the robust weight factor: W^T W = weight Q_ll^-1.
  return (problem.whitening(i) * a).squaredNorm() / factor;
}

}  // namespace

NormalDiagonal normal_diagonal_contributions(const RebuiltAdjustment& rebuilt,
                                             const std::string& name, const std::string& file,
                                             std::size_t count) {
  const lsq::Problem& problem = rebuilt.built.problem;
  const Component component = find_component(problem, name, file);
  NormalDiagonal diagonal;
  std::vector<NormalContribution> all;
  for (lsq::ObservationId i = 0; i < problem.observation_count(); ++i) {
    if (!problem.observation(i).active) continue;
    const double value = information(problem, i, component);
    if (value == 0) continue;
    all.push_back({observation_key(rebuilt.block, rebuilt.built, i), value});
    diagonal.total += value;
  }
  if (problem.state(component.block, component.index) == lsq::ComponentState::weighted) {
    const double sigma = problem.prior_sigma(component.block, component.index);
    all.push_back({{"prior", "", ""}, 1.0 / (sigma * sigma)});
    diagonal.total += all.back().share;
  }
  for (NormalContribution& contribution : all) contribution.share /= diagonal.total;
  std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.share > b.share; });
  all.resize(std::min(all.size(), count));
  diagonal.largest = std::move(all);
  return diagonal;
}

}  // namespace alidade::models
