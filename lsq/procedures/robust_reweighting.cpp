// Iteratively reweighted least squares; see robust_reweighting.hpp.
#include "alidade/lsq/procedures/robust_reweighting.hpp"

#include <algorithm>
#include <cmath>

namespace alidade::lsq {
namespace {

// The weights f(t) from the standardised residuals of the latest solve
// (active observations; the others keep theirs) into `next`, t into
// `test`; returns the largest change against `weight`.
double next_weights(const Problem& problem, const Reliability& reliability,
                    const RobustSettings& settings, const std::vector<double>& weight,
                    std::vector<double>& next, std::vector<double>& test) {
  double largest_change = 0;
  next = weight;
  for (ObservationId i = 0; i < problem.observation_count(); ++i) {
    if (!problem.observation(i).active) continue;
    test[i] = standardised_residual(reliability, i, weight[i]);
    next[i] = robust_weight(test[i], settings);
    largest_change = std::max(largest_change, std::abs(next[i] - weight[i]));
  }
  return largest_change;
}

void set_weight_factors(Problem& problem, const std::vector<double>& weight) {
  for (ObservationId i = 0; i < problem.observation_count(); ++i)
    problem.set_weight_factor(i, weight[i]);
}

}  // namespace

RobustReweighting reweight_robustly(AssessedAdjustment& adjustment,
                                    const RobustReweightingOptions& options) {
  Problem& problem = adjustment.problem();
  RobustReweighting out;
  out.weight.assign(problem.observation_count(), 1.0);
  out.test.assign(problem.observation_count(), 0.0);
  std::vector<double> next;
  for (;;) {
    out.largest_change = next_weights(problem, adjustment.quality().reliability, options.weights,
                                      out.weight, next, out.test);
    out.settled = out.largest_change < options.settled_change;
    if (out.settled || out.rounds == options.max_rounds) break;
    out.weight = next;
    set_weight_factors(problem, out.weight);
    ++out.rounds;
    out.solves.append(adjustment.solve());
    if (!adjustment.assessed()) break;
  }
  return out;
}

std::vector<RejectedObservation> reject_suspects(AssessedAdjustment& adjustment,
                                                 const RobustReweighting& reweighting,
                                                 const RejectionRules& rules) {
  Problem& problem = adjustment.problem();
  const double critical = adjustment.settings().w_critical();
  const std::vector<double>& test = reweighting.test;
  std::vector<ObservationId> suspects;
  for (ObservationId i = 0; i < problem.observation_count(); ++i)
    if (problem.observation(i).active && reweighting.weight[i] < 1 && test[i] > critical)
      suspects.push_back(i);
  std::stable_sort(suspects.begin(), suspects.end(),
                   [&](ObservationId a, ObservationId b) { return test[a] > test[b]; });
  std::vector<RejectedObservation> rejected;
  for (const ObservationId i : suspects) {
    if (!rules.allows(i)) continue;
    problem.set_active(i, false);
    rules.notify(i);
    rejected.push_back({i, 0, test[i], critical});
  }
  return rejected;
}

SolverSummary restore_a_priori_weights(AssessedAdjustment& adjustment,
                                       RobustReweighting& reweighting) {
  std::fill(reweighting.weight.begin(), reweighting.weight.end(), 1.0);
  set_weight_factors(adjustment.problem(), reweighting.weight);
  return adjustment.solve();
}

std::vector<ObservationId> downweighted_observations(const RobustReweighting& reweighting) {
  const std::vector<double>& weight = reweighting.weight;
  std::vector<ObservationId> out;
  for (ObservationId i = 0; i < static_cast<ObservationId>(weight.size()); ++i)
    if (weight[i] < 1) out.push_back(i);
  std::stable_sort(out.begin(), out.end(),
                   [&](ObservationId a, ObservationId b) { return weight[a] < weight[b]; });
  return out;
}

}  // namespace alidade::lsq
