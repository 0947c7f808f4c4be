// Foerstner's variance components; see variance_components.hpp.
#include "alidade/lsq/procedures/variance_components.hpp"

#include <algorithm>
#include <cmath>

namespace alidade::lsq {
namespace {

// Whether group g's factor is estimated at all (it has active observations and redundancy).
bool estimable(const GroupStatistics& group) {
  return group.redundancy > 0 && group.count > 0;
}

// Sets the estimated factors of the latest solve except those of the kept
// groups; returns the largest relative change.
double set_estimated_factors(Problem& problem, const std::vector<GroupStatistics>& groups,
                             const std::vector<GroupId>& kept) {
  double largest_change = 0;
  for (GroupId g = 0; g < static_cast<GroupId>(groups.size()); ++g) {
    const GroupStatistics& group = groups[g];
    if (!estimable(group) || std::find(kept.begin(), kept.end(), g) != kept.end()) continue;
    largest_change =
        std::max(largest_change, std::abs(group.estimated_factor / group.variance_factor - 1));
    problem.set_variance_factor(g, group.estimated_factor);
  }
  return largest_change;
}

}  // namespace

VarianceComponents estimate_variance_components(AssessedAdjustment& adjustment,
                                                const VarianceComponentOptions& options) {
  VarianceComponents out;
  const std::vector<GroupStatistics>& first = adjustment.quality().groups;
  for (GroupId g = 0; g < static_cast<GroupId>(first.size()); ++g)
    if (estimable(first[g]) && first[g].redundancy < options.minimum_redundancy)
      out.kept.push_back(g);
  while (out.rounds < options.max_rounds) {
    out.largest_change =
        set_estimated_factors(adjustment.problem(), adjustment.quality().groups, out.kept);
    out.settled = out.largest_change < options.settled_change;
    if (out.settled) break;
    ++out.rounds;
    out.solves.append(adjustment.solve());
    if (!adjustment.assessed()) break;
  }
  return out;
}

}  // namespace alidade::lsq
