// The last state of an adjustment that was not solved (see last_state.hpp).
#include "alidade/models/pipeline/last_state.hpp"

#include "alidade/models/observations/observation_kind.hpp"
#include "alidade/models/pipeline/last_state_summary.hpp"
#include "alidade/models/pipeline/result_assembly.hpp"

#include <cmath>
#include <limits>
#include <vector>

namespace alidade::models {
namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

ObservationResult last_observation(const BlockProblem& built, const Block& block,
                                   lsq::ObservationId i) {
  const lsq::Problem& problem = built.problem;
  const auto& record = problem.observation(i);
  ObservationResult observation;
  observation.kind = built.source[static_cast<std::size_t>(i)].kind;
  observation.index = built.source[static_cast<std::size_t>(i)].index;
  observation.group = record.group;
  describe_source(block, built.source[static_cast<std::size_t>(i)], observation.photo,
                  observation.point);
  observation.components = describe(observation.kind).observed(block, observation.index);
  const int m = problem.residual_size(i);
  std::vector<double> residual(static_cast<std::size_t>(m), kNaN);
  if (!problem.evaluate(i, residual.data(), nullptr)) residual.assign(residual.size(), kNaN);
  const auto covariance = problem.covariance(i);
  const double factor = problem.variance_factor(record.group);
  const std::vector<double> unknown(static_cast<std::size_t>(m), kNaN);
  observation.residual = residual;
  for (int c = 0; c < m; ++c) observation.sigma.push_back(std::sqrt(covariance(c, c) * factor));
  observation.redundancy = observation.w = observation.tau = unknown;
  observation.mdb = observation.external = unknown;
  observation.block_test = kNaN;
  observation.rejected = !record.active;
  return observation;
}

// Group statistics without a redundancy: count and the factor in use.
std::vector<lsq::GroupStatistics> last_group_statistics(const lsq::Problem& problem) {
  std::vector<lsq::GroupStatistics> statistics(static_cast<std::size_t>(problem.group_count()));
  for (lsq::GroupId g = 0; g < problem.group_count(); ++g) {
    auto& group = statistics[static_cast<std::size_t>(g)];
    group.name = problem.group_name(g);
    group.redundancy = group.vtpv = group.estimated_factor = kNaN;
    group.variance_factor = problem.variance_factor(g);
  }
  for (lsq::ObservationId i = 0; i < problem.observation_count(); ++i)
    if (problem.observation(i).active)
      statistics[static_cast<std::size_t>(problem.observation(i).group)].count +=
          problem.residual_size(i);
  return statistics;
}

void last_parameters(const BlockProblem& built, const Eigen::VectorXd& given,
                     AdjustmentResult& result) {
  const lsq::Problem& problem = built.problem;
  std::vector<bool> photo_or_point(static_cast<std::size_t>(problem.block_count()), false);
  for (const auto* ids : {&built.photo, &built.point})
    for (const lsq::BlockId b : *ids)
      if (b >= 0) photo_or_point[static_cast<std::size_t>(b)] = true;
  for (lsq::BlockId b = 0; b < problem.block_count(); ++b) {
    if (!built.reported[static_cast<std::size_t>(b)]) continue;
    const auto values = problem.values(b);
    for (int c = 0; c < problem.block_size(b); ++c) {
      ParameterResult parameter;
      parameter.name = problem.component_name(b, c);
      parameter.value = values[static_cast<std::size_t>(c)];
      parameter.given = given(problem.offset(b) + c);
      parameter.difference = parameter.value - parameter.given;
      parameter.auxiliary = !photo_or_point[static_cast<std::size_t>(b)];
      const ReportedState reported =
          reported_state(problem, result.block, b, c, parameter.auxiliary);
      parameter.state = reported.state;
      parameter.prior_sigma = reported.prior_sigma;
      parameter.sigma = parameter.state == ParameterState::fixed ? 0 : kNaN;
      parameter.t_value = kNaN;
      result.parameters.push_back(std::move(parameter));
    }
  }
}

}  // namespace

void fill_last_state(const BlockProblem& built, const Eigen::VectorXd& given,
                     AdjustmentResult& result) {
  const lsq::Problem& problem = built.problem;
  for (lsq::ObservationId i = 0; i < problem.observation_count(); ++i)
    result.observations.push_back(last_observation(built, result.block, i));
  fill_groups(problem, last_group_statistics(problem), result, result.groups);
  last_parameters(built, given, result);
  store_estimates(built, result.block);
  result.last_state = summarise_last_state(result);
}

}  // namespace alidade::models
