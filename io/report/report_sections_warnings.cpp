// Report section "Warnings": what is suspect about the project or the run
// (AdjustmentResult::warnings, docs/troubleshooting.md), one paragraph each
// with its check's name, and with snooping=on the number of rejections
// against the number alpha alone would produce (RejectionCheck). Written
// near the top of the report, since a warning changes how everything below
// is to be read.
#include "alidade/io/report/report_sections.hpp"

#include <fmt/format.h>

namespace alidade::io::report {
namespace {

void write_rejection_check(const models::RejectionCheck& check, std::ostream& out) {
  if (!check.performed) return;
  out << fmt::format(
      "Rejections: {} observation{} rejected; alpha0 = {} alone would reject about {:.1f} of the "
      "{} tested residual components (at most {} with probability 99.9 %).\n",
      check.rejected, check.rejected == 1 ? "" : "s", check.alpha0, check.expected, check.tested,
      check.upper_bound);
}

}  // namespace

void write_warnings(const models::AdjustmentResult& r, std::ostream& out) {
  if (r.warnings.empty() && !r.rejection_check.performed) return;
  heading(out, fmt::format("Warnings ({})", r.warnings.size()));
  for (const models::Warning& warning : r.warnings)
    out << fmt::format("!!! {}: {}\n", warning.check, warning.message);
  if (r.warnings.empty()) out << "none\n";
  write_rejection_check(r.rejection_check, out);
}

}  // namespace alidade::io::report
