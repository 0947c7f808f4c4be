// Progress lines on stderr; see progress_printer.hpp.
#include "alidade/cli/progress_printer.hpp"

#include "alidade/cli/iteration_remark.hpp"

#include <fmt/core.h>

namespace alidade::cli {
namespace {

std::string phase_name(const models::ProgressEvent& event) {
  return event.round.empty() ? event.phase : event.round + ": " + event.phase;
}

}  // namespace

void ProgressPrinter::phase(const models::ProgressEvent& event) {
  if (!event.finished) {
    if (open_line_) fmt::print(stderr, "\n");
    fmt::print(stderr, "{} ...", phase_name(event));
    std::fflush(stderr);
    open_line_ = true;
    return;
  }
  if (open_line_)
    fmt::print(stderr, " {:.3f} s\n", event.seconds);
  else
    fmt::print(stderr, "{}: {:.3f} s\n", phase_name(event), event.seconds);
  open_line_ = false;
}

void ProgressPrinter::iteration(const lsq::IterationInfo& info) {
  if (open_line_) fmt::print(stderr, "\n");
  open_line_ = false;
  fmt::print(stderr, "{:3d}  sigma0 {:.4f}  max |dx|/sigma {:.2e}  lambda {:.1e}  {:6.3f} s{}\n",
             info.iteration, info.sigma0, info.max_correction_ratio, info.lambda, info.seconds,
             iteration_remark(info));
}

}  // namespace alidade::cli
