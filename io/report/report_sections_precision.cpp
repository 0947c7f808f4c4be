// Report section: the precision summary (models/pipeline/precision_summary.hpp):
// mean and largest a posteriori sigmas of the photo positions (m) and
// attitudes (arc-seconds) and of the tie points (m), the worst named, and the
// external reliability with the bounds it sets on the points and the
// auxiliary parameters (in their display units, io/report/parameter_units.hpp).
#include "alidade/io/report/report_sections.hpp"

#include "alidade/io/report/angle_format.hpp"
#include "alidade/io/report/parameter_units.hpp"

#include <fmt/format.h>

#include <string_view>

namespace alidade::io::report {

namespace {

bool is_angle(const std::string& component) {
  return component == "omega" || component == "phi" || component == "kappa";
}

// A sigma: arc-seconds with 2 decimals for angles, m with 4 otherwise.
std::string sigma_text(const models::SigmaSummary& s, double sigma) {
  if (is_angle(s.component)) return fmt::format("{:.2f}", arcsec_from_rad(sigma));
  return fmt::format("{:.4f}", sigma);
}

void write_sigmas(const models::PrecisionSummary& p, std::ostream& out) {
  out << fmt::format("{:<16} {:<6} {:>6} {:>10} {:>10} {:<7} {}\n", "quantity", "comp", "count",
                     "mean", "largest", "unit", "largest at");
  for (const auto& s : p.sigmas)
    out << fmt::format("{:<16} {:<6} {:>6} {:>10} {:>10} {:<7} {}\n", s.quantity, s.component,
                       s.count, sigma_text(s, s.mean), sigma_text(s, s.largest),
                       is_angle(s.component) ? "arcsec" : "m", s.worst);
}

void write_external(const models::PrecisionSummary& p, std::ostream& out) {
  out << "\nExternal reliability: largest bar-delta0 per group (active observations)\n";
  out << fmt::format("{:<10} {:>10}  {:<16} {:<16} {:<8} {}\n", "group", "bar-delta0", "photo",
                     "point", "comp", "uncontrolled");
  for (const auto& g : p.external)
    out << fmt::format("{:<10} {:>10.2f}  {:<16} {:<16} {:<8} {}\n", g.group, g.largest,
                       g.photo.empty() ? "-" : g.photo, g.point.empty() ? "-" : g.point,
                       g.component.empty() ? "-" : g.component, g.uncontrolled);
  out << fmt::format(
      "uncontrolled: components with a redundancy number below {} (their blunders barely show\n"
      "in any residual), not in the largest bar-delta0.\n",
      models::kMinControlledRedundancy);
  out << fmt::format(
      "An undetected blunder of the size of an observation's MDB shifts an estimate by at most\n"
      "bar-delta0 of its sigmas: at most {:.2f} sigmas here. Bounds on the effect:\n",
      p.largest_external);
  for (const auto& e : p.tie_points)
    out << fmt::format("  {:<40} {:>12.4f} m\n", e.name + " (largest sigma)", e.bound);
  for (const auto& e : p.auxiliary) {
    const DisplayUnit unit = display_unit(e.name);
    out << fmt::format("  {:<40} {:>12.4f}{}\n", e.name, e.bound * unit.per_si, unit.unit);
  }
}

}  // namespace

void write_precision_summary(const models::AdjustmentResult& r, std::ostream& out) {
  const auto& p = r.precision;
  if (p.sigmas.empty() && p.external.empty()) return;
  heading(out, "Precision summary");
  write_sigmas(p, out);
  out << "sigma a posteriori = sigma0 sqrt(q); attitude angles omega phi kappa.\n";
  write_external(p, out);
}

}  // namespace alidade::io::report
