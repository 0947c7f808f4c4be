// Report section "Last state" of an adjustment that was not solved (no
// convergence, rank deficiency, cofactors not available): why, from the
// residuals v = computed - observed at the last values
// (models/pipeline/last_state.hpp) normalised by their a priori sigma
// (v / sigma, no redundancy numbers being available), the statistics the
// result holds (models/pipeline/last_state_summary.hpp):
//   - per group: components, RMS and largest |v / sigma|, models undefined;
//   - per photo: image rays and RMS of x, y (natural unit) and v / sigma,
//     the worst first;
//   - the largest |v / sigma| with their photo and point;
//   - rank deficiency: each undetermined parameter with the remedy for its kind.
#include "alidade/io/report/display_units.hpp"
#include "alidade/io/report/report_sections.hpp"

#include "alidade/models/observations/observation_kind.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace alidade::io::report {
namespace {

constexpr std::size_t kWorstPhotos = 15;
constexpr std::size_t kLargestResiduals = 20;

struct Normalised {
  const models::ObservationResult* observation;
  int component;
  double value;  // v / sigma
};

std::vector<Normalised> normalised_residuals(const models::AdjustmentResult& r) {
  std::vector<Normalised> all;
  for (const auto& o : r.observations)
    for (std::size_t c = 0; c < o.residual.size() && c < o.sigma.size(); ++c)
      all.push_back({&o, static_cast<int>(c), o.residual[c] / o.sigma[c]});
  return all;
}

// largest |v / sigma| of a kind or photo: 0 when none is defined.
double largest(const models::ComponentStatistics& s) {
  return s.count > 0 ? s.largest_abs : 0.0;
}

void write_kinds(const models::LastStateSummary& last_state, std::ostream& out) {
  out << "Normalised residuals v / sigma per kind (about 1 when the weights fit):\n";
  out << fmt::format("{:<10} {:>10} {:>12} {:>12} {:>10}\n", "kind", "components", "RMS v/sigma",
                     "max |v/s|", "undefined");
  for (const models::KindLastState& k : last_state.kinds)
    out << fmt::format("{:<10} {:>10} {:>12.3g} {:>12.3g} {:>10}\n", k.kind, k.normalised.count,
                       k.normalised.rms, largest(k.normalised), k.normalised.skipped);
}

void write_photos(const models::LastStateSummary& last_state, std::ostream& out) {
  const std::vector<models::PhotoLastState>& worst = last_state.photos;
  if (worst.empty()) return;
  const models::NaturalUnit& unit = *last_state.ray_unit;
  out << fmt::format("\nImage residuals per photo (worst {} of {} by RMS v/sigma):\n",
                     std::min(kWorstPhotos, worst.size()), worst.size());
  out << fmt::format("{:<12} {:>6} {:>12} {:>12} {:>12}\n", "photo", "rays",
                     fmt::format("RMS x ({})", display_unit(unit).name),
                     fmt::format("RMS y ({})", display_unit(unit).name), "RMS v/sigma");
  for (std::size_t k = 0; k < worst.size() && k < kWorstPhotos; ++k) {
    const models::PhotoLastState& p = worst[k];
    out << fmt::format("{:<12} {:>6} {:>12.3g} {:>12.3g} {:>12.3g}\n", p.photo, p.rays,
                       to_display(unit, p.x.rms), to_display(unit, p.y.rms), p.normalised.rms);
  }
}

void write_largest(const models::Block& block, std::vector<Normalised> all, std::ostream& out) {
  const auto magnitude = [](const Normalised& n) {
    return std::isfinite(n.value) ? std::fabs(n.value) : -1.0;
  };
  const std::size_t n = std::min(all.size(), kLargestResiduals);
  std::partial_sort(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(n), all.end(),
                    [&](const auto& a, const auto& b) { return magnitude(a) > magnitude(b); });
  out << fmt::format("\nLargest residuals (top {} by |v / sigma|):\n", n);
  out << fmt::format("{:<8} {:<12} {:<16} {:<8} {:>14} {:>10} {}\n", "kind", "photo", "point",
                     "comp", "v", "v/sigma", "unit");
  for (std::size_t i = 0; i < n; ++i) {
    const auto& o = *all[i].observation;
    const models::ObservationKindInfo& kind = models::describe(o.kind);
    const int c = all[i].component;
    const int full = o.components[static_cast<std::size_t>(c)];
    const models::NaturalUnit unit = kind.unit_of(block, full);
    write_line(out,
               fmt::format("{:<8} {:<12} {:<16} {:<8} {:>14.4g} {:>10.3g} {:<7} {}", kind.name,
                           o.photo.empty() ? "-" : o.photo, o.point.empty() ? "-" : o.point,
                           kind.component_name(block, full),
                           to_display(unit, o.residual[static_cast<std::size_t>(c)]), all[i].value,
                           display_unit(unit).name, o.rejected ? "rejected" : ""));
  }
}

// The first part of a parameter's name: photo, point, camera, mount, gps_drift, ...
std::string kind_of(const std::string& name) {
  return name.substr(0, name.find('.'));
}

bool is_photo_or_point(const std::string& kind) {
  return kind == "photo" || kind == "point";
}

// The remedy for undetermined parameters of one kind; photos and points that
// move together with auxiliary parameters follow those.
const char* remedy(const std::string& kind, bool with_auxiliary) {
  if (is_photo_or_point(kind) && with_auxiliary)
    return "they move together with the parameters above: their remedy first";
  if (kind == "point")
    return "measured in fewer than two photos or with nearly parallel rays: measure them in "
           "another photo, or delete their image records";
  if (kind == "photo")
    return "fewer than three usable image points and no GPS/IMU to hold them: measure more "
           "points, or give them GPS and IMU observations";
  if (kind == "camera")
    return "the calibration is not determined by this block: remove it from estimate (or give "
           "it a sigma, sigma.NAME=), or add control, cross strips or a second flying height";
  if (kind == "mount")
    return "lever arm, boresight or sync not determined: remove it from estimate or give it a "
           "sigma (sigma.NAME=), or fly strips in opposite directions with control";
  if (kind == "gps_drift" || kind == "imu_drift")
    return "a drift no control holds: use scope=block, or add control or cross strips to every "
           "strip";
  if (kind == "datum")
    return "the datum transfer needs at least three control points, spread in plan and height";
  return "no observation determines it: fix it, give it a sigma, or add observations";
}

// The names of one kind, the first few of them.
std::string names_of(const std::vector<std::string>& names, const std::string& kind) {
  constexpr std::size_t kShown = 6;
  std::string text;
  std::size_t count = 0;
  for (const std::string& name : names)
    if (kind_of(name) == kind && count++ < kShown) text += (text.empty() ? "" : ", ") + name;
  if (count > kShown) text += fmt::format(", ... ({} more)", count - kShown);
  return fmt::format("{} ({}): {}", kind, count, text);
}

// Kinds in order of first appearance, auxiliary kinds before photos and points.
std::vector<std::string> kinds_of(const std::vector<std::string>& names) {
  std::vector<std::string> kinds;
  for (const std::string& name : names)
    if (std::find(kinds.begin(), kinds.end(), kind_of(name)) == kinds.end())
      kinds.push_back(kind_of(name));
  std::stable_partition(kinds.begin(), kinds.end(),
                        [](const std::string& kind) { return !is_photo_or_point(kind); });
  return kinds;
}

void write_undetermined(const models::AdjustmentResult& r, std::ostream& out) {
  const auto& names = r.summary.undetermined_parameters;
  if (names.empty()) return;
  const std::vector<std::string> kinds = kinds_of(names);
  const bool with_auxiliary = !is_photo_or_point(kinds.front());
  out << "\nUndetermined parameters and what to do:\n";
  for (const std::string& kind : kinds) {
    write_line(out, "  " + names_of(names, kind));
    write_line(out, std::string("      ") + remedy(kind, with_auxiliary));
  }
  out << "A block needs a datum besides: GPS on the photos, or at least three control points "
         "(two in plan and three in height).\n";
}

}  // namespace

void write_last_state(const models::AdjustmentResult& r, std::ostream& out) {
  if (r.summary.converged()) return;
  heading(out, "Last state: why the adjustment was not solved");
  out << fmt::format("{}\n", r.summary.message.empty() ? "(no message)" : r.summary.message);
  write_undetermined(r, out);
  if (r.observations.empty()) return;
  out << '\n';
  const std::vector<Normalised> all = normalised_residuals(r);
  write_kinds(r.last_state, out);
  write_photos(r.last_state, out);
  write_largest(r.block, all, out);
  out << "v = computed - observed at the last values; sigma: a priori. Without a solution there "
         "are no redundancy numbers, w-tests or parameter sigmas.\n";
}

}  // namespace alidade::io::report
