// Data snooping (Baarda): the w-test of every active observation component
// (lsq/statistics.hpp), one rejection at a time. Among the active
// observations the caller's rules allow to reject, the one with the
// largest |w| over its components (finite values only; the first one on
// ties) is switched off when that |w| exceeds the critical value
// k = TestSettings::w_critical() (3.29 for alpha0 = 0.001), and the problem
// re-solved; repeated until no such |w| exceeds k, or until
// `max_rejections`. One at a time because a gross error spreads into the
// residuals of the observations it shares parameters with: after its
// rejection theirs fall back. Rejected observations stay in the problem,
// inactive, and are tested as predictions in every later assessment.
#pragma once

#include "alidade/lsq/procedures/assessed_adjustment.hpp"
#include "alidade/lsq/procedures/rejection.hpp"
#include "alidade/lsq/procedures/solve_history.hpp"

#include <vector>

namespace alidade::lsq {

struct DataSnoopingOptions {
  int max_rejections = 1000;
};

struct DataSnooping {
  std::vector<RejectedObservation> rejections;  // in order, rounds 1, 2, ...
  bool settled = false;  // the last assessed solve has no rejectable |w| above critical
  SolveHistory solves;   // the re-solves, one per rejection
};

// Snoops starting from the adjustment's latest, assessed solve. Stops early
// when a re-solve is not assessed (adjustment.assessed() is then false and
// solves.summary says why; the rejection before it is listed).
DataSnooping snoop_data(AssessedAdjustment& adjustment, const DataSnoopingOptions& options,
                        const RejectionRules& rules);

}  // namespace alidade::lsq
