// SVG figures of one adjustment; see svg_plots.hpp.
#include "alidade/io/report/svg_plots.hpp"

#include "alidade/io/report/svg_plots_canvas.hpp"
#include "alidade/io/report/svg_plots_layout.hpp"
#include "alidade/io/report/svg_plots_plan.hpp"
#include "alidade/io/report/svg_plots_sensors.hpp"
#include "alidade/models/observations/observation_kind.hpp"

#include <Eigen/Geometry>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <optional>
#include <unordered_map>

namespace alidade::io {

namespace {

using svg::fit;
using svg::kHeightPx;
using svg::kWidthPx;
using svg::plan_of;

// The RMS per axis of the result (models/pipeline/checkpoint_statistics.hpp),
// as report.txt gives it; 0 where no check point was intersected.
std::string title(const models::CheckpointStatistics& statistics) {
  const auto rms = [&](int a) {
    const models::ComponentStatistics& s = statistics.difference[a];
    if (statistics.intersected == 0) return std::string("0.000");
    return std::isfinite(s.rms) ? fmt::format("{:.3f}", s.rms) : std::string("-");
  };
  return fmt::format("Check points, given - intersected: RMS X {} m, Y {} m, H {} m", rms(0),
                     rms(1), rms(2));
}

std::string checkpoint_differences(const models::AdjustmentResult& r) {
  const auto& block = r.block;
  std::unordered_map<std::string, const models::Point*> by_id;
  for (const auto& p : block.points) by_id.emplace(p.id, &p);
  struct Item {
    std::string id;
    std::optional<Eigen::Vector2d> xy;
    Eigen::Vector3d d;
  };
  const svg::Plan plan = plan_of(block);
  std::vector<Item> items;
  std::vector<Eigen::Vector2d> positions;
  double max_plan = 0, max_h = 0;
  for (const auto& c : r.checkpoints) {
    if (!c.failure.empty()) continue;
    Item item{c.point, std::nullopt, c.difference};
    if (const auto it = by_id.find(c.point); it != by_id.end()) {
      item.xy = plan(it->second->given);
      positions.push_back(*item.xy);
    }
    max_plan = std::max(max_plan, c.difference.head<2>().norm());
    max_h = std::max(max_h, std::fabs(c.difference.z()));
    items.push_back(item);
  }
  svg::Document doc(kWidthPx, kHeightPx, title(r.checkpoint_statistics));
  if (items.empty()) {
    doc.text(kWidthPx / 2, kHeightPx / 2, "no intersected check points", R"(text-anchor="middle")");
    return doc.str();
  }
  // Planimetry: vectors scaled so the longest is a tenth of the points' extent,
  // the panel fitted around points and vector ends.
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(HUGE_VAL), hi = -lo;
  for (const auto& p : positions) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const double extent = positions.empty() ? 1.0 : std::max(1.0, (hi - lo).maxCoeff());
  const double scale = max_plan > 0 ? 0.1 * extent / max_plan : 1.0;
  std::vector<Eigen::Vector2d> drawn = positions;
  for (const auto& item : items)
    if (item.xy && item.d.head<2>().allFinite())  // X and Y given
      drawn.push_back(*item.xy + scale * item.d.head<2>());
  const svg::Panel plan_panel = fit({100, 50, kWidthPx - 130, 400}, drawn);
  doc.axes(plan_panel, "X (m)", "Y (m)");
  for (const auto& item : items) {
    if (!item.xy) continue;
    const double x = plan_panel.px(item.xy->x()), y = plan_panel.py(item.xy->y());
    doc.circle(x, y, 2.5, R"(class="checkpoint" fill="black")");
    if (!item.d.head<2>().allFinite()) continue;
    doc.line(x, y, plan_panel.px(item.xy->x() + scale * item.d.x()),
             plan_panel.py(item.xy->y() + scale * item.d.y()),
             R"(class="vector" stroke="#d62728" stroke-width="1.5")");
  }
  // Scale bar: a round length near the longest vector.
  const double bar_m = max_plan > 0 ? svg::nice_ticks(0, max_plan, 2).back() : 1.0;
  const double bar_px = plan_panel.px(plan_panel.x0 + scale * bar_m) - plan_panel.left;
  doc.line(plan_panel.left + 10, plan_panel.top + 15, plan_panel.left + 10 + bar_px,
           plan_panel.top + 15, R"(stroke="#d62728" stroke-width="2")");
  doc.text(plan_panel.left + 14 + bar_px, plan_panel.top + 19,
           fmt::format("{:g} m difference", bar_m), R"(font-size="11")");
  // Heights: one bar per check point.
  const double n = static_cast<double>(items.size());
  const double h_range = std::max(max_h, 1e-3) * 1.15;
  const svg::Panel bars{100, 530, kWidthPx - 130, 170, 0, n, -h_range, h_range};
  doc.axes(bars, "check point", "dH (m)", false);
  const double bar_w = bars.width / n * 0.6;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const double centre = bars.px(static_cast<double>(i) + 0.5);
    const double y0 = bars.py(0), y1 = bars.py(items[i].d.z());
    if (std::isfinite(y1))  // H given
      doc.rect(centre - bar_w / 2, std::min(y0, y1), bar_w, std::fabs(y1 - y0),
               R"(class="bar" fill="#1f77b4")");
    if (items.size() <= 40)
      doc.text(centre, bars.top + bars.height + 16, items[i].id,
               R"(font-size="10" text-anchor="middle")");
  }
  return doc.str();
}

}  // namespace

void write_plots(const models::AdjustmentResult& result, const std::filesystem::path& dir,
                 const PlotOptions& options) {
  svg::write_atomic(dir / "attitude_residuals.svg",
                    svg::photo_residual_plot(result, models::ObservedQuantity::attitude,
                                             "Attitude residuals per photo along the strips",
                                             "no IMU observations"));
  svg::write_atomic(
      dir / "gps_residuals.svg",
      svg::photo_residual_plot(result, models::ObservedQuantity::position,
                               "GPS residuals per photo along the strips", "no GPS observations"));
  svg::write_atomic(dir / "block_layout.svg", svg::block_layout(result, options.ray_fan));
  svg::write_atomic(dir / "checkpoint_differences.svg", checkpoint_differences(result));
}

}  // namespace alidade::io
