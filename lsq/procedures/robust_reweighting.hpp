// Robust (M-) estimation by iteratively reweighted least squares.
//
// From an assessed solve every active observation i gets the weight factor
// w_i = f(t_i) of its standardised residual t_i (the weight functions f and
// the definition of t: lsq/robust_weights.hpp), P_i -> w_i P_i
// (Problem::set_weight_factor), and the problem is re-solved from the
// current estimates. This is repeated until no weight would change by
// `settled_change` or more, so that the weights in use are those their own
// solution gives, or until `max_rounds` re-solves. Weights are not
// cumulative: each round's come from that round's residuals alone, so an
// observation down-weighted early recovers when the solution moves away
// from a gross error, and for Huber's function the fixed point is Huber's
// M-estimate. Inactive observations keep their weight.
//
// For data snooping after the reweighting, reject_suspects turns the
// down-weighted observations whose t exceeds the w-test's critical value
// into rejections, and restore_a_priori_weights re-solves with every
// weight 1, so that later tests work on an ordinary least-squares solution.
#pragma once

#include "alidade/lsq/procedures/assessed_adjustment.hpp"
#include "alidade/lsq/procedures/rejection.hpp"
#include "alidade/lsq/procedures/solve_history.hpp"
#include "alidade/lsq/robust_weights.hpp"

#include <vector>

namespace alidade::lsq {

struct RobustReweightingOptions {
  RobustSettings weights;        // the weight function and its constant
  int max_rounds = 30;           // re-solves with new weights, at most
  double settled_change = 0.01;  // settled: no weight would change by this much or more
};

struct RobustReweighting {
  std::vector<double> weight;  // per observation: its weight factor in the problem (1: a priori)
  std::vector<double> test;    // per observation: t at the last assessed solve (0: never active)
  int rounds = 0;              // re-solves with new weights (the last one may have failed)
  bool settled = false;        // the weights in use reproduce themselves within settled_change
  double largest_change = 0;   // max |f(t_i) - w_i| at the last assessed solve
  SolveHistory solves;         // the re-solves
};

// Reweights starting from the adjustment's latest, assessed solve, whose
// observations carry their a priori weights (factor 1). Stops early when a
// re-solve is not assessed (adjustment.assessed() is then false and
// solves.summary says why).
RobustReweighting reweight_robustly(AssessedAdjustment& adjustment,
                                    const RobustReweightingOptions& options);

// Switches off every active observation with weight < 1 and t above
// adjustment.settings().w_critical(), largest t first (equal t in
// observation order), each where `rules` allow it at its turn; returns them
// (round 0, w = t). Neither the weights nor the solution change.
std::vector<RejectedObservation> reject_suspects(AssessedAdjustment& adjustment,
                                                 const RobustReweighting& reweighting,
                                                 const RejectionRules& rules);

// Every weight factor back to 1 (in the problem and in reweighting.weight)
// and the problem re-solved; returns the summary of that solve.
SolverSummary restore_a_priori_weights(AssessedAdjustment& adjustment,
                                       RobustReweighting& reweighting);

// The observations with weight < 1, ascending weight (equal weights in observation order).
std::vector<ObservationId> downweighted_observations(const RobustReweighting& reweighting);

}  // namespace alidade::lsq
