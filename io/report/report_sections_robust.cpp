// Report section of the robust reweighting (adjust robust=huber|danish):
// the weight function, the rounds, and every down-weighted observation with
// its residual components by name, standardised residual and final weight.
#include "alidade/io/report/display_units.hpp"
#include "alidade/io/report/report_sections.hpp"
#include "alidade/models/observations/observation_kind.hpp"

#include <fmt/format.h>

#include <string>

namespace alidade::io::report {

namespace {

std::string weight_function(const models::RobustResult& robust) {
  if (robust.function == models::Robust::huber)
    return fmt::format("Huber: w = 1 for t <= k, k / t beyond, k = {:g}", robust.constant);
  return fmt::format("Danish: w = 1 for t <= c, exp(1 - (t/c)^2) beyond, c = {:g}",
                     robust.constant);
}

// "X=0.512 Z=-0.031": each residual row by its component's name.
std::string residuals(const models::Block& block, const models::RobustObservation& o) {
  const models::ObservationKindInfo& kind = models::describe(o.kind);
  std::string text;
  for (std::size_t c = 0; c < o.residual.size(); ++c) {
    const int full = c < o.components.size() ? o.components[c] : -1;
    text += fmt::format("{}{}={}", text.empty() ? "" : " ", kind.component_name(block, full),
                        in_unit(kind.unit_of(block, full), o.residual[c], 3));
  }
  return text;
}

// The unit of the residuals: the kind's, or per component where they differ.
std::string natural_unit_names(const models::Block& block, const models::RobustObservation& o) {
  const models::ObservationKindInfo& kind = models::describe(o.kind);
  if (!kind.block_component_unit) return std::string(display_unit(kind.unit).name);
  std::string names;
  for (const int c : o.components)
    names += std::string(names.empty() ? "" : ",") +
             std::string(display_unit(kind.unit_of(block, c)).name);
  return names;
}

}  // namespace

void write_robust(const models::AdjustmentResult& r, std::ostream& out) {
  const models::RobustResult& robust = r.robust;
  if (robust.function == models::Robust::off) return;
  heading(out, "Robust reweighting");
  out << weight_function(robust) << ";\n"
      << "t = |v| / (sigma sqrt(r)): residual over its a priori sigma (a priori sigma0 = 1),\n"
      << "largest component of each observation; P -> w P for the whole observation.\n";
  out << fmt::format("{} reweighted rounds; weights {} (largest change {:.4f}, limit 0.01).\n",
                     robust.rounds, robust.settled ? "settled" : "NOT settled",
                     robust.largest_change);
  if (robust.downweighted.empty()) {
    out << "no observation down-weighted\n";
    return;
  }
  out << fmt::format("{:<8} {:>8} {:<12} {:<16} {:>9} {:>10}  {} ({})\n", "kind", "index", "photo",
                     "point", "t", "weight", "v", "natural units");
  for (const auto& o : robust.downweighted)
    write_line(out, fmt::format("{:<8} {:>8} {:<12} {:<16} {:>9.2f} {:>10.2e}  {} {} {}",
                                models::observation_kind_name(o.kind), o.index,
                                o.photo.empty() ? "-" : o.photo, o.point.empty() ? "-" : o.point,
                                o.test, o.weight, residuals(r.block, o),
                                natural_unit_names(r.block, o), o.rejected ? "rejected" : ""));
  out << fmt::format("{} observations down-weighted (w < 1). ", robust.downweighted.size());
  if (robust.weights_in_final)
    out << "The final adjustment and its statistics use these weights.\n";
  else
    out << fmt::format(
        "With data snooping on, those with t > {:.2f} are rejected\nand the final adjustment "
        "has all weights 1.\n",
        r.settings.w_critical());
}

}  // namespace alidade::io::report
