#include "alidade/io/report/svg_plots_canvas.hpp"
#include "alidade/io/files/atomic_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace alidade::io::svg {

std::string escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::vector<double> nice_ticks(double lo, double hi, int count) {
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return {lo};
  const double raw = (hi - lo) / std::max(count, 1);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (const double m : {1.0, 2.0, 5.0, 10.0})
    if (m * magnitude >= raw) {
      step = m * magnitude;
      break;
    }
  std::vector<double> ticks;
  for (double t = std::ceil(lo / step) * step; t <= hi + 1e-9 * step; t += step)
    ticks.push_back(std::fabs(t) < 1e-12 * step ? 0.0 : t);
  return ticks;
}

std::string tick_label(double value, double step) {
  const int decimals = step > 0 ? std::max(0, static_cast<int>(-std::floor(std::log10(step)))) : 0;
  return fmt::format("{:.{}f}", value, decimals);
}

double Panel::px(double x) const {
  return left + (x - x0) / (x1 - x0) * width;
}
double Panel::py(double y) const {
  return top + (y1 - y) / (y1 - y0) * height;
}

void Panel::equal_scale() {
  const double sx = (x1 - x0) / width, sy = (y1 - y0) / height;
  if (sx > sy) {
    const double grow = (sx * height - (y1 - y0)) / 2;
    y0 -= grow;
    y1 += grow;
  } else {
    const double grow = (sy * width - (x1 - x0)) / 2;
    x0 -= grow;
    x1 += grow;
  }
}

Document::Document(double width_px, double height_px, const std::string& title)
    : width_px_(width_px), height_px_(height_px) {
  rect(0, 0, width_px, height_px, R"(fill="white")");
  text(width_px / 2, 24, title, R"(class="title" text-anchor="middle" font-size="16")");
}

void Document::text(double x, double y, const std::string& s, const std::string& attributes) {
  body_ += fmt::format(R"(<text x="{:.1f}" y="{:.1f}" {}>{}</text>)", x, y, attributes, escape(s));
  body_ += '\n';
}

void Document::line(double x1, double y1, double x2, double y2, const std::string& attributes) {
  body_ += fmt::format(R"(<line x1="{:.1f}" y1="{:.1f}" x2="{:.1f}" y2="{:.1f}" {}/>)", x1, y1, x2,
                       y2, attributes);
  body_ += '\n';
}

void Document::polyline(const std::vector<std::pair<double, double>>& points_px,
                        const std::string& attributes) {
  std::string points;
  for (const auto& [x, y] : points_px) points += fmt::format("{:.1f},{:.1f} ", x, y);
  if (!points.empty()) points.pop_back();
  body_ += fmt::format(R"(<polyline points="{}" fill="none" {}/>)", points, attributes);
  body_ += '\n';
}

void Document::circle(double x, double y, double r, const std::string& attributes) {
  body_ += fmt::format(R"(<circle cx="{:.1f}" cy="{:.1f}" r="{:.1f}" {}/>)", x, y, r, attributes);
  body_ += '\n';
}

void Document::rect(double x, double y, double w, double h, const std::string& attributes) {
  body_ += fmt::format(R"(<rect x="{:.1f}" y="{:.1f}" width="{:.1f}" height="{:.1f}" {}/>)", x, y,
                       w, h, attributes);
  body_ += '\n';
}

void Document::path(const std::string& d, const std::string& attributes) {
  body_ += fmt::format(R"(<path d="{}" {}/>)", d, attributes);
  body_ += '\n';
}

void Document::axes(const Panel& p, const std::string& x_label, const std::string& y_label,
                    bool x_ticks) {
  rect(p.left, p.top, p.width, p.height, R"(fill="none" stroke="black")");
  const std::string tick = R"(stroke="black")";
  const std::string label = R"(font-size="11")";
  const auto xs = x_ticks ? nice_ticks(p.x0, p.x1, 6) : std::vector<double>{};
  for (const double t : xs) {
    const double x = p.px(t);
    line(x, p.top + p.height, x, p.top + p.height + 5, tick);
    text(x, p.top + p.height + 18, tick_label(t, xs.size() > 1 ? xs[1] - xs[0] : 1),
         label + R"( text-anchor="middle")");
  }
  const auto ys = nice_ticks(p.y0, p.y1, 5);
  for (const double t : ys) {
    const double y = p.py(t);
    line(p.left - 5, y, p.left, y, tick);
    text(p.left - 8, y + 4, tick_label(t, ys.size() > 1 ? ys[1] - ys[0] : 1),
         label + R"( text-anchor="end")");
  }
  if (p.y0 < 0 && p.y1 > 0)
    line(p.left, p.py(0), p.left + p.width, p.py(0), R"(stroke="gray" stroke-dasharray="4,3")");
  text(p.left + p.width / 2, p.top + p.height + 36, x_label,
       R"(font-size="12" text-anchor="middle")");
  const double yx = p.left - 72, yy = p.top + p.height / 2;
  text(yx, yy, y_label,
       fmt::format(
           R"svg(font-size="12" text-anchor="middle" transform="rotate(-90 {:.1f} {:.1f})")svg", yx,
           yy));
}

std::string Document::str() const {
  return fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"{0:.0f}\" "
      "height=\"{1:.0f}\" viewBox=\"0 0 {0:.0f} {1:.0f}\" font-family=\"sans-serif\">\n{2}</svg>\n",
      width_px_, height_px_, body_);
}

void write_atomic(const std::filesystem::path& file, const std::string& content) {
  write_file_atomically(file, [&](std::ostream& out) { out << content; });
}

}  // namespace alidade::io::svg
