// The progress of `alidade adjust` on stderr: every timed phase of the run
// (models/pipeline/progress.hpp) as "NAME ... 1.234 s", a solve's step as
// "ROUND: STEP ... 1.234 s", and between the start and the end of a solve its
// iteration lines (the fields bench/run_comparison.sh reads, with
// cli/iteration_remark.hpp). A phase whose end follows other lines is closed on
// a line of its own, "NAME: 1.234 s".
#pragma once

#include "alidade/lsq/solver.hpp"
#include "alidade/models/pipeline/progress.hpp"

namespace alidade::cli {

class ProgressPrinter {
 public:
  void phase(const models::ProgressEvent& event);
  void iteration(const lsq::IterationInfo& info);

 private:
  bool open_line_ = false;  // a phase's "NAME ..." waits for its time
};

}  // namespace alidade::cli
