// Several solves of one problem reported as one: a procedure that re-solves
// after changing weights, variance factors or the active set keeps the
// history of its solves, and a sequence of procedures joins theirs.
//
// The joined summary's iterations and seconds are the sums of the solves',
// its log is their logs one after the other, initial_vtpv is the first
// solve's, and everything else (termination, message, final_vtpv, sigma0,
// redundancy, ...) is the latest solve's.
#pragma once

#include "alidade/lsq/solver.hpp"

namespace alidade::lsq {

struct SolveHistory {
  int solves = 0;         // the number of solves appended
  SolverSummary summary;  // of all of them (default while there are none)

  void append(const SolverSummary& solve);
  // The solves of `later` (a history that followed this one) appended.
  void append(const SolveHistory& later);
};

}  // namespace alidade::lsq
