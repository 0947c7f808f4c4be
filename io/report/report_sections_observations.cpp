// Report sections about observations: check-point differences (the seed
// paper's Table 1, here intersected - given, the sign of every difference in
// report.txt: computed - given), data-snooping rejections and the largest
// residuals. The check-point RMS is the result's
// (models/pipeline/checkpoint_statistics.hpp).
#include "alidade/io/report/display_units.hpp"
#include "alidade/io/report/report_sections.hpp"

#include "alidade/models/observations/observation_kind.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace alidade::io::report {

namespace {

constexpr std::size_t kLargestResiduals = 20;

struct Component {
  const models::ObservationResult* observation;
  int component;
  double abs_w;
};

std::string metres(double v) {
  return std::isfinite(v) ? fmt::format("{:.3f}", v) : "-";
}

double at(const models::ObservationRows<double>& values, int i) {
  return i < static_cast<int>(values.size()) ? values[i] : std::nan("");
}

}  // namespace

void write_checkpoints(const models::AdjustmentResult& r, std::ostream& out) {
  if (r.checkpoints.empty()) return;
  heading(out, "Check points: intersected - given");
  out << fmt::format("{:<16} {:>10} {:>10} {:>10} {:>6}\n", "point", "dX (m)", "dY (m)", "dH (m)",
                     "rays");
  for (const auto& c : r.checkpoints) {
    if (!c.failure.empty()) {
      out << fmt::format("{:<16} not intersected: {}\n", c.point, c.failure);
      continue;
    }
    // The result holds given - intersected (models/pipeline/adjustment_result.hpp).
    out << fmt::format("{:<16} {:>10} {:>10} {:>10} {:>6}\n", c.point, metres(-c.difference.x()),
                       metres(-c.difference.y()), metres(-c.difference.z()), c.rays);
  }
  const models::CheckpointStatistics& s = r.checkpoint_statistics;
  if (s.intersected == 0) return;
  out << fmt::format("{:<16} {:>10} {:>10} {:>10} {:>6}\n", "RMS", metres(s.difference[0].rms),
                     metres(s.difference[1].rms), metres(s.difference[2].rms), s.intersected);
  out << fmt::format("RMS over {} of {} check points, X Y H in frame axes", s.intersected,
                     r.checkpoints.size());
  if (s.difference[0].count != s.intersected || s.difference[1].count != s.intersected ||
      s.difference[2].count != s.intersected)
    out << fmt::format("; over {} / {} / {} in X / Y / H ('-': not given)", s.difference[0].count,
                       s.difference[1].count, s.difference[2].count);
  out << ".\n";
}

void write_rejections(const models::AdjustmentResult& r, std::ostream& out) {
  heading(out, "Data snooping");
  if (r.rejections.empty()) {
    out << "no observation rejected\n";
    return;
  }
  out << fmt::format("{:>5} {:<8} {:>8} {:<12} {:<16} {:>9} {:>9}\n", "round", "kind", "index",
                     "photo", "point", "|w|", "critical");
  for (const auto& j : r.rejections)
    out << fmt::format("{:>5} {:<8} {:>8} {:<12} {:<16} {:>9.2f} {:>9.2f}\n", j.round,
                       models::observation_kind_name(j.kind), j.index,
                       j.photo.empty() ? "-" : j.photo, j.point.empty() ? "-" : j.point,
                       std::fabs(j.w), j.critical);
  out << "Rejected observations are not in the adjustment; they are tested as predictions.\n";
}

void write_largest_residuals(const models::AdjustmentResult& r, std::ostream& out) {
  if (!r.summary.converged()) return;  // no w-tests: the last state section lists v / sigma
  std::vector<Component> all;
  for (const auto& o : r.observations)
    for (int c = 0; c < static_cast<int>(o.residual.size()); ++c) {
      const double w = std::fabs(at(o.w, c));
      all.push_back({&o, c, std::isfinite(w) ? w : -1.0});
    }
  if (all.empty()) return;
  const std::size_t n = std::min(all.size(), kLargestResiduals);
  std::partial_sort(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(n), all.end(),
                    [](const Component& a, const Component& b) { return a.abs_w > b.abs_w; });
  heading(out, fmt::format("Largest residuals (top {} by |w|)", n));
  out << fmt::format("{:<8} {:<12} {:<16} {:<8} {:>12} {:>8} {:>7} {:>12} {}\n", "kind", "photo",
                     "point", "comp", "v", "w", "r", "MDB", "unit");
  for (std::size_t i = 0; i < n; ++i) {
    const auto& o = *all[i].observation;
    const models::ObservationKindInfo& kind = models::describe(o.kind);
    const int c = all[i].component;
    const models::NaturalUnit unit = kind.unit_of(r.block, o.components[c]);
    write_line(
        out,
        fmt::format("{:<8} {:<12} {:<16} {:<8} {:>12} {:>8.2f} {:>7.3f} {:>12} {:<7} {}", kind.name,
                    o.photo.empty() ? "-" : o.photo, o.point.empty() ? "-" : o.point,
                    kind.component_name(r.block, o.components[c]), in_unit(unit, o.residual[c], 3),
                    at(o.w, c), at(o.redundancy, c), in_unit(unit, at(o.mdb, c), 3),
                    display_unit(unit).name, o.rejected ? "rejected" : ""));
  }
  out << fmt::format(
      "v = computed - observed; w: Baarda w-test (critical {:.2f} at alpha0 = {}); r: redundancy "
      "number;\nMDB: minimal detectable bias (alpha0 = {}, beta = {}).\n",
      r.settings.w_critical(), r.settings.alpha0, r.settings.alpha0, r.settings.beta);
}

}  // namespace alidade::io::report
