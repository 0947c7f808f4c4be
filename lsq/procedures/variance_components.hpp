// Estimation of variance components (Foerstner): the a priori covariance of
// each observation group g is Q_g scaled by the group's variance factor
// s_g^2. From an assessed solve with factors s_g^2 the estimate is
//
//   s_g^2 := s_g^2 v_g^T P_g v_g / r_g       (GroupStatistics::estimated_factor)
//
// with v_g^T P_g v_g the group's share of v^T P v and r_g the sum of its
// redundancy numbers, both of that solve. The estimates are set
// (Problem::set_variance_factor) and the problem re-solved, until every
// factor changes by less than `settled_change` relative, or until
// `max_rounds` re-solves. The estimate that settles is set without a
// re-solve: the factors then in use differ from those of the last solve by
// less than `settled_change`.
//
// A group whose redundancy is below `minimum_redundancy` keeps its factor
// (`kept`): under normal errors v_g^T P_g v_g / s_g^2 ~ chi^2(r_g), so the
// estimate's relative sampling sigma is sqrt(2 / r_g) (0.45 at r_g = 10,
// 0.78 at r_g = 3.3). Such an estimate means little, and iterating it
// feeds back: a group with few observations that happens to fit well
// gets a smaller factor, hence more weight, hence smaller residuals, and
// its factor can fall towards 0 without settling. The decision is taken on
// the first (a priori) solve's redundancy, so the set of kept groups does
// not change between rounds. Groups without active observations or without
// redundancy keep their factor too (and are not listed).
#pragma once

#include "alidade/lsq/procedures/assessed_adjustment.hpp"
#include "alidade/lsq/procedures/solve_history.hpp"

#include <vector>

namespace alidade::lsq {

struct VarianceComponentOptions {
  int max_rounds = 10;             // re-solves with new factors, at most
  double settled_change = 0.01;    // settled: every factor changes by less than this, relative
  double minimum_redundancy = 10;  // r_g below this: the group keeps its factor
};

struct VarianceComponents {
  int rounds = 0;             // re-solves with new factors (the last one may have failed)
  bool settled = false;       // the last estimate changed every factor by less than settled_change
  double largest_change = 0;  // max |estimate / factor - 1| of the last estimate (estimated groups)
  std::vector<GroupId> kept;  // groups kept at their factor: redundancy below the minimum
  SolveHistory solves;        // the re-solves
};

// Iterates from the adjustment's latest, assessed solve. Stops early when a
// re-solve is not assessed (adjustment.assessed() is then false and
// solves.summary says why).
VarianceComponents estimate_variance_components(AssessedAdjustment& adjustment,
                                                const VarianceComponentOptions& options);

}  // namespace alidade::lsq
