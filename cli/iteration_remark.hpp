// The remark at the end of a progress line of `alidade adjust` and
// `alidade bal`: "", "  (rejected)", "  (factor reused)" (a chord step,
// docs/adjustment.md section 4) or "  (factor reused, rejected)".
// bench/run_comparison.sh reads the "rejected" and the fields before it.
#pragma once

#include "alidade/lsq/solver.hpp"

namespace alidade::cli {

inline const char* iteration_remark(const lsq::IterationInfo& info) {
  if (info.reused_factorization)
    return info.accepted ? "  (factor reused)" : "  (factor reused, rejected)";
  return info.accepted ? "" : "  (rejected)";
}

}  // namespace alidade::cli
