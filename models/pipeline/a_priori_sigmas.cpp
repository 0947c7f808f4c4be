// A priori sigmas per group and their source; see a_priori_sigmas.hpp.
#include "alidade/models/pipeline/a_priori_sigmas.hpp"

#include "alidade/models/observations/observation_kind.hpp"
#include "alidade/models/pipeline/adjustment_result.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace alidade::models {
namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string uniform_source(const Block& block) {
  const SourceLocation& where = block.sigmas.where;
  if (where.line == 0) return "uniform: the built-in default";
  return "uniform: the sigma record at " + where.file + ":" + std::to_string(where.line);
}

// Widens [smallest, largest] of component `c` by `sigma`.
void widen(GroupSigmas& group, std::size_t c, double sigma) {
  double& lo = group.smallest[c];
  double& hi = group.largest[c];
  lo = std::isnan(lo) ? sigma : std::min(lo, sigma);
  hi = std::isnan(hi) ? sigma : std::max(hi, sigma);
}

}  // namespace

std::vector<GroupSigmas> a_priori_sigmas(const BlockProblem& built,
                                         const AdjustmentResult& result) {
  const lsq::Problem& problem = built.problem;
  std::vector<GroupSigmas> groups(static_cast<std::size_t>(problem.group_count()));
  for (lsq::GroupId g = 0; g < problem.group_count(); ++g) {
    groups[g].group = problem.group_name(g);
    groups[g].variance_factor = problem.variance_factor(g);
  }
  for (lsq::ObservationId i = 0; i < problem.observation_count(); ++i) {
    const ObservationResult& observation = result.observations[static_cast<std::size_t>(i)];
    GroupSigmas& group = groups[problem.observation(i).group];
    const auto full = static_cast<std::size_t>(describe(observation.kind).full_size(result.block));
    group.smallest.resize(full, kNaN);
    group.largest.resize(full, kNaN);
    ++group.observations;
    const auto covariance = problem.covariance(i);
    for (int c = 0; c < problem.residual_size(i); ++c)
      widen(group, static_cast<std::size_t>(observation.components[c]),
            std::sqrt(covariance(c, c)));
  }
  for (GroupSigmas& group : groups) {
    bool uniform = true;
    for (std::size_t c = 0; c < group.smallest.size(); ++c)
      uniform = uniform && (std::isnan(group.smallest[c]) || group.smallest[c] == group.largest[c]);
    group.source = uniform ? uniform_source(result.block)
                           : "per record: sigma= or cov= of the observation records, the "
                             "default for the others";
    const ObservationKindInfo& kind = describe_group(group.group);
    if (kind.sigma_source) group.source = kind.sigma_source(result.block);
  }
  return groups;
}

}  // namespace alidade::models
