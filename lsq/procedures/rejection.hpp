// Rejections of the procedures that switch observations off (data snooping,
// and the rejection of suspects after robust reweighting): the record of one
// rejection, and the caller's rules on what may be rejected.
#pragma once

#include "alidade/lsq/problem.hpp"

#include <functional>

namespace alidade::lsq {

struct RejectedObservation {
  ObservationId observation = 0;
  int round = 0;        // data-snooping round, 1-based; 0: a suspect of robust reweighting
  double w = 0;         // the test value above critical that rejected it (a suspect's t)
  double critical = 0;  // TestSettings::w_critical()
};

// Rules of the problem's domain that the procedures do not know, e.g. that a
// rejection must leave enough observations to determine a block.
struct RejectionRules {
  // Whether observation i may be rejected now: asked of every candidate, so
  // the answer may depend on the rejections made so far. Empty: every one may.
  std::function<bool(ObservationId)> may_reject;
  // Told of every rejection as it is made (after the observation is switched off).
  std::function<void(ObservationId)> on_reject;

  bool allows(ObservationId i) const { return !may_reject || may_reject(i); }
  void notify(ObservationId i) const {
    if (on_reject) on_reject(i);
  }
};

}  // namespace alidade::lsq
