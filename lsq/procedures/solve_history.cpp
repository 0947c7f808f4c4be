// Several solves as one; see solve_history.hpp.
#include "alidade/lsq/procedures/solve_history.hpp"

#include <utility>
#include <vector>

namespace alidade::lsq {

void SolveHistory::append(const SolverSummary& solve) {
  const bool first = solves == 0;
  const int iterations = first ? 0 : summary.iterations;
  auto log = first ? std::vector<IterationInfo>{} : std::move(summary.log);
  const double initial_vtpv = first ? solve.initial_vtpv : summary.initial_vtpv;
  const double seconds = first ? 0 : summary.seconds;
  summary = solve;
  summary.iterations += iterations;
  log.insert(log.end(), solve.log.begin(), solve.log.end());
  summary.log = std::move(log);
  summary.initial_vtpv = initial_vtpv;
  summary.seconds += seconds;
  ++solves;
}

void SolveHistory::append(const SolveHistory& later) {
  if (later.solves == 0) return;
  append(later.summary);
  solves += later.solves - 1;
}

}  // namespace alidade::lsq
