// Report sections about observations: check-point differences (the seed
// paper's Table 1), data-snooping rejections and the largest residuals.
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

double at(const models::ObservationRows<double>& values, int i) {
  return i < static_cast<int>(values.size()) ? values[i] : std::nan("");
}

}  // namespace

void write_checkpoints(const models::AdjustmentResult& r, std::ostream& out) {
  if (r.checkpoints.empty()) return;
  heading(out, "Check points: given - intersected");
  out << fmt::format("{:<16} {:>10} {:>10} {:>10} {:>6}\n", "point", "dX (m)", "dY (m)", "dH (m)",
                     "rays");
  Eigen::Vector3d sum_sq = Eigen::Vector3d::Zero();
  int used = 0;
  for (const auto& c : r.checkpoints) {
    if (!c.failure.empty()) {
      out << fmt::format("{:<16} not intersected: {}\n", c.point, c.failure);
      continue;
    }
    const auto& d = c.difference;
    out << fmt::format("{:<16} {:>10.3f} {:>10.3f} {:>10.3f} {:>6}\n", c.point, d.x(), d.y(), d.z(),
                       c.rays);
    sum_sq += d.cwiseAbs2();
    ++used;
  }
  if (used == 0) return;
  const Eigen::Vector3d rms = (sum_sq / used).cwiseSqrt();
  out << fmt::format("{:<16} {:>10.3f} {:>10.3f} {:>10.3f} {:>6}\n", "RMS", rms.x(), rms.y(),
                     rms.z(), used);
  out << fmt::format("RMS over {} of {} check points, X Y H in frame axes.\n", used,
                     r.checkpoints.size());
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
