// The photo residual plots; see svg_plots_sensors.hpp.
#include "alidade/io/report/svg_plots_sensors.hpp"
#include "alidade/io/report/display_units.hpp"

#include "alidade/io/report/svg_plots_plan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

namespace alidade::io::svg {

namespace {

struct Sample {
  double t_s = 0;
  std::vector<double> v, sigma;  // per component of the full set, natural unit; NaN: not observed
};

struct Series {
  const models::ObservationKindInfo* kind = nullptr;
  std::map<int, std::vector<Sample>> strips;  // strip index (-1: none) -> samples in time order
  double extent = 0;                          // largest |v| or sigma
};

Sample sample_of(const models::ObservationKindInfo& kind, const models::ObservationResult& o,
                 double t_s) {
  Sample s{t_s, std::vector<double>(kind.full_size(), NAN),
           std::vector<double>(kind.full_size(), NAN)};
  for (std::size_t c = 0; c < o.residual.size(); ++c) {
    s.v[o.components[c]] = to_display(kind.unit, o.residual[c]);
    if (c < o.sigma.size()) s.sigma[o.components[c]] = to_display(kind.unit, o.sigma[c]);
  }
  return s;
}

Series series_of(const models::AdjustmentResult& r, models::ObservedQuantity quantity) {
  Series series;
  for (const auto& o : r.observations) {
    const models::ObservationKindInfo& kind = models::describe(o.kind);
    const int photo = kind.photo(r.block, o.index);
    if (kind.quantity != quantity || photo < 0 || kind.point(r.block, o.index) >= 0) continue;
    if (series.kind != nullptr && series.kind != &kind) continue;
    series.kind = &kind;
    const auto& p = r.block.photos[photo];
    const Sample s = sample_of(kind, o, p.t_s);
    for (std::size_t c = 0; c < s.v.size(); ++c)
      if (!std::isnan(s.v[c]))
        series.extent =
            std::max({series.extent, std::fabs(s.v[c]), std::isnan(s.sigma[c]) ? 0.0 : s.sigma[c]});
    series.strips[p.strip].push_back(s);
  }
  for (auto& [strip, samples] : series.strips)
    std::stable_sort(samples.begin(), samples.end(),
                     [](const Sample& a, const Sample& b) { return a.t_s < b.t_s; });
  return series;
}

std::string strip_name(const models::Block& block, int strip) {
  return strip >= 0 && strip < static_cast<int>(block.strips.size()) ? block.strips[strip].id
                                                                     : "no strip";
}

// One strip's band and polyline in panel `panel` for component `c`, photos from x = first.
void draw_strip(Document& doc, const Panel& panel, const std::vector<Sample>& samples, int c,
                double first, const char* colour) {
  std::vector<std::pair<double, double>> line, band_top, band_bottom;
  double x = first;
  for (const auto& s : samples) {
    ++x;
    if (std::isnan(s.v[c])) continue;
    line.emplace_back(panel.px(x), panel.py(s.v[c]));
    if (std::isnan(s.sigma[c])) continue;
    band_top.emplace_back(panel.px(x), panel.py(s.sigma[c]));
    band_bottom.emplace_back(panel.px(x), panel.py(-s.sigma[c]));
  }
  if (line.empty()) return;
  if (!band_top.empty()) {
    std::string d;
    for (const auto& [px, py] : band_top)
      d += fmt::format("{}{:.1f},{:.1f}", d.empty() ? "M" : "L", px, py);
    for (auto it = band_bottom.rbegin(); it != band_bottom.rend(); ++it)
      d += fmt::format("L{:.1f},{:.1f}", it->first, it->second);
    doc.path(
        d + "Z",
        fmt::format(R"(class="sigma-band" fill="{}" fill-opacity="0.15" stroke="none")", colour));
  }
  doc.polyline(line, fmt::format(R"(class="strip" stroke="{}" stroke-width="1.5")", colour));
}

}  // namespace

std::string photo_residual_plot(const models::AdjustmentResult& r,
                                models::ObservedQuantity quantity, const std::string& title,
                                const std::string& missing) {
  const Series series = series_of(r, quantity);
  Document doc(kWidthPx, kHeightPx, title);
  if (series.kind == nullptr) {
    doc.text(kWidthPx / 2, kHeightPx / 2, missing, R"(text-anchor="middle")");
    return doc.str();
  }
  double total = 0;
  for (const auto& [strip, samples] : series.strips)
    total += static_cast<double>(samples.size()) + 1;
  const int panels = series.kind->full_size();
  const double panel_h = (kHeightPx - 60 - panels * 60) / panels,
               range = std::max(series.extent, 1e-9) * 1.1;
  for (int c = 0; c < panels; ++c) {
    const Panel panel{100, 50 + c * (panel_h + 60), kWidthPx - 130, panel_h,
                      0,   std::max(total, 2.0),    -range,         range};
    doc.axes(panel, c == panels - 1 ? "photo (strips in order, time within a strip)" : "",
             fmt::format("{} ({})", series.kind->component_name(c),
                         display_unit(series.kind->unit).name));
    double first = 0;
    std::size_t colour = 0;
    for (const auto& [strip, samples] : series.strips) {
      const char* stroke = strip_colour(colour++);
      draw_strip(doc, panel, samples, c, first, stroke);
      if (c == 0)
        doc.text(panel.px(first + 1), panel.top - 4, strip_name(r.block, strip),
                 fmt::format(R"(class="strip-label" font-size="10" fill="{}")", stroke));
      first += static_cast<double>(samples.size()) + 1;
    }
  }
  doc.text(100, kHeightPx - 12,
           "lines: residuals v = computed - observed per strip; shaded: +/- a priori sigma",
           R"(font-size="11")");
  return doc.str();
}

}  // namespace alidade::io::svg
