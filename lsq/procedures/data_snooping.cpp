// Data snooping; see data_snooping.hpp.
#include "alidade/lsq/procedures/data_snooping.hpp"

#include <cmath>
#include <optional>

namespace alidade::lsq {
namespace {

struct LargestW {
  ObservationId observation = 0;
  double w = 0;
};

// Largest |w| over the components of the active observations the rules allow to reject.
std::optional<LargestW> largest_w(const Problem& problem, const Reliability& r,
                                  const RejectionRules& rules) {
  std::optional<LargestW> best;
  for (ObservationId i = 0; i < problem.observation_count(); ++i) {
    if (!problem.observation(i).active || !rules.allows(i)) continue;
    for (int c = 0; c < problem.residual_size(i); ++c) {
      const double w = r.w[r.first[i] + c];
      if (std::isfinite(w) && (!best || std::abs(w) > std::abs(best->w))) best = LargestW{i, w};
    }
  }
  return best;
}

}  // namespace

DataSnooping snoop_data(AssessedAdjustment& adjustment, const DataSnoopingOptions& options,
                        const RejectionRules& rules) {
  Problem& problem = adjustment.problem();
  const double critical = adjustment.settings().w_critical();
  DataSnooping out;
  for (int round = 1; round <= options.max_rejections; ++round) {
    const auto worst = largest_w(problem, adjustment.quality().reliability, rules);
    out.settled = !worst || std::abs(worst->w) <= critical;
    if (out.settled) break;
    out.rejections.push_back({worst->observation, round, worst->w, critical});
    problem.set_active(worst->observation, false);
    rules.notify(worst->observation);
    out.solves.append(adjustment.solve());
    if (!adjustment.assessed()) break;
  }
  return out;
}

}  // namespace alidade::lsq
