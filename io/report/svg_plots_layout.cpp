// The block-layout plan; see svg_plots_layout.hpp.
#include "alidade/io/report/svg_plots_layout.hpp"

#include "alidade/io/report/svg_plots.hpp"
#include "alidade/io/report/svg_plots_plan.hpp"

#include <Eigen/Geometry>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <vector>

namespace alidade::io::svg {

namespace {

using Points2 = std::vector<Eigen::Vector2d>;

// Plan positions of the photo centres and points (absent where unknown).
struct Positions {
  std::vector<std::optional<Eigen::Vector2d>> photo, point;
  std::vector<double> photo_height_m;  // frame Z, or height over the tangent plane
  Points2 all;
};

Positions positions_of(const models::Block& block, const Plan& plan) {
  Positions p;
  p.photo.resize(block.photos.size());
  p.point.resize(block.points.size());
  p.photo_height_m.assign(block.photos.size(), 0.0);
  const Eigen::Vector3d up = plan.east.cross(plan.north);
  for (std::size_t i = 0; i < block.photos.size(); ++i)
    if (const auto c = photo_centre(block.photos[i])) {
      p.all.push_back(*(p.photo[i] = plan(*c)));
      p.photo_height_m[i] = plan.tangent ? (*c - plan.origin).dot(up) : c->z();
    }
  for (std::size_t i = 0; i < block.points.size(); ++i)
    if (const auto q = point_position(block.points[i])) p.all.push_back(*(p.point[i] = plan(*q)));
  return p;
}

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

// Andrew's monotone chain: the hull counter-clockwise, without repeating the first point.
Points2 convex_hull(Points2 points) {
  std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (points.size() < 3) return points;
  Points2 hull(2 * points.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < points.size(); hull[k++] = points[i++])
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
  for (std::size_t i = points.size() - 1, lower = k + 1; i > 0; hull[k++] = points[--i])
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i - 1]) <= 0) --k;
  hull.resize(k - 1);
  return hull;
}

struct StripLine {
  int strip = -1;
  std::vector<int> photos;  // time order, with a known centre
  double mean_height_m = 0;
  int height_group = 0;
};

std::vector<StripLine> strip_lines(const models::Block& block, const Positions& p) {
  std::map<int, StripLine> strips;
  for (int i = 0; i < static_cast<int>(block.photos.size()); ++i)
    if (p.photo[i] && block.photos[i].strip >= 0) strips[block.photos[i].strip].photos.push_back(i);
  std::vector<StripLine> lines;
  for (auto& [strip, line] : strips) {
    line.strip = strip;
    std::stable_sort(line.photos.begin(), line.photos.end(),
                     [&](int a, int b) { return block.photos[a].t_s < block.photos[b].t_s; });
    for (const int i : line.photos) line.mean_height_m += p.photo_height_m[i];
    line.mean_height_m /= static_cast<double>(line.photos.size());
    lines.push_back(std::move(line));
  }
  return lines;
}

// Groups of flying heights: their mean heights, and each strip's group.
std::vector<double> group_heights(std::vector<StripLine>& lines) {
  std::vector<StripLine*> order;
  for (auto& line : lines) order.push_back(&line);
  std::sort(order.begin(), order.end(),
            [](const auto* a, const auto* b) { return a->mean_height_m < b->mean_height_m; });
  std::vector<double> sum;
  std::vector<int> count;
  for (std::size_t i = 0; i < order.size(); ++i) {
    if (i == 0 || order[i]->mean_height_m - order[i - 1]->mean_height_m > kFlyingHeightGap_m)
      sum.push_back(0), count.push_back(0);
    order[i]->height_group = static_cast<int>(sum.size()) - 1;
    sum.back() += order[i]->mean_height_m;
    ++count.back();
  }
  for (std::size_t g = 0; g < sum.size(); ++g) sum[g] /= count[g];
  return sum;
}

const char* dash_of(int group) {
  static const char* const kDashes[] = {"", "8,4", "2,3", "10,3,2,3"};
  return kDashes[static_cast<std::size_t>(group) % 4];
}

void draw_footprints(Document& doc, const Panel& panel, const models::Block& block,
                     const Positions& p, const std::vector<StripLine>& lines) {
  std::vector<Points2> seen(block.photos.size());
  for (const auto& image : block.images)
    if (image.photo >= 0 && image.point >= 0 && p.point[image.point])
      seen[image.photo].push_back(*p.point[image.point]);
  std::vector<const char*> colour(block.photos.size(), "#555555");
  for (std::size_t s = 0; s < lines.size(); ++s)
    for (const int i : lines[s].photos) colour[i] = strip_colour(s);
  for (std::size_t i = 0; i < block.photos.size(); ++i) {
    const Points2 hull = convex_hull(seen[i]);
    if (hull.size() < 3) continue;
    std::string d;
    for (const auto& q : hull)
      d += fmt::format("{}{:.1f},{:.1f}", d.empty() ? "M" : "L", panel.px(q.x()), panel.py(q.y()));
    doc.path(
        d + "Z",
        fmt::format(
            R"(class="footprint" fill="{0}" fill-opacity="0.04" stroke="{0}" stroke-opacity="0.35" stroke-width="0.6")",
            colour[i]));
  }
}

std::vector<const models::ImageObservation*> drawable_rays(const models::Block& block,
                                                           const Positions& p) {
  std::vector<const models::ImageObservation*> rays;
  for (const auto& image : block.images)
    if (image.photo >= 0 && image.point >= 0 && p.photo[image.photo] && p.point[image.point])
      rays.push_back(&image);
  return rays;
}

std::size_t ray_stride(std::size_t rays) {
  return std::max<std::size_t>(1, (rays + kMaxLayoutRays - 1) / kMaxLayoutRays);
}

void draw_ray_fan(Document& doc, const Panel& panel, const Positions& p,
                  const std::vector<const models::ImageObservation*>& rays) {
  for (std::size_t i = 0; i < rays.size(); i += ray_stride(rays.size())) {
    const auto& a = *p.photo[rays[i]->photo];
    const auto& b = *p.point[rays[i]->point];
    doc.line(panel.px(b.x()), panel.py(b.y()), panel.px(a.x()), panel.py(a.y()),
             R"(class="ray" stroke="#1f77b4" stroke-width="0.5" stroke-opacity="0.6")");
  }
}

void draw_strips(Document& doc, const Panel& panel, const models::Block& block, const Positions& p,
                 const std::vector<StripLine>& lines) {
  for (std::size_t s = 0; s < lines.size(); ++s) {
    const StripLine& line = lines[s];
    std::vector<std::pair<double, double>> px;
    for (const int i : line.photos)
      px.emplace_back(panel.px(p.photo[i]->x()), panel.py(p.photo[i]->y()));
    const char* colour = strip_colour(s);
    doc.polyline(
        px, fmt::format(R"(class="strip-line" stroke="{}" stroke-width="2" stroke-dasharray="{}")",
                        colour, dash_of(line.height_group)));
    const auto label = [&](int photo, const std::pair<double, double>& at, const char* anchor) {
      doc.text(at.first, at.second - 7, block.photos[photo].id,
               fmt::format(R"(class="photo-label" font-size="9" fill="{}" text-anchor="{}")",
                           colour, anchor));
    };
    label(line.photos.front(), px.front(), "end");
    if (line.photos.size() > 1) label(line.photos.back(), px.back(), "start");
    doc.text(
        px.front().first, px.front().second + 14, block.strips[line.strip].id,
        fmt::format(
            R"(class="strip-label" font-size="10" font-weight="bold" fill="{}" text-anchor="end")",
            colour));
  }
}

void draw_centres(Document& doc, const Panel& panel, const Positions& p) {
  for (const auto& xy : p.photo) {
    if (!xy) continue;
    const double x = panel.px(xy->x()), y = panel.py(xy->y()), s = 3;
    doc.path(fmt::format("M{:.1f},{:.1f}L{:.1f},{:.1f}M{:.1f},{:.1f}L{:.1f},{:.1f}", x - s, y - s,
                         x + s, y + s, x - s, y + s, x + s, y - s),
             R"(class="centre" stroke="black" stroke-width="1")");
  }
}

void draw_ground_points(Document& doc, const Panel& panel, const models::Block& block,
                        const Positions& p) {
  for (std::size_t i = 0; i < block.points.size(); ++i) {
    const auto& point = block.points[i];
    if (!p.point[i] || point.kind == models::PointKind::tie) continue;
    const double x = panel.px(p.point[i]->x()), y = panel.py(p.point[i]->y());
    const bool control = point.kind == models::PointKind::control;
    doc.circle(x, y, 5,
               control ? R"(class="control" fill="red" stroke="darkred")"
                       : R"(class="check" fill="none" stroke="green" stroke-width="2")");
    doc.text(x + 7, y + 4, point.id,
             fmt::format(R"(class="point-label" font-size="11" fill="{}")",
                         control ? "darkred" : "darkgreen"));
  }
}

void draw_legend(Document& doc, const std::vector<double>& heights) {
  double x = 100;
  const double y = kHeightPx - 30;
  for (std::size_t g = 0; g < heights.size(); ++g) {
    doc.line(x, y - 4, x + 30, y - 4,
             fmt::format(R"(stroke="black" stroke-width="2" stroke-dasharray="{}")",
                         dash_of(static_cast<int>(g))));
    doc.text(x + 34, y, fmt::format("flying height {:.0f} m", heights[g]),
             R"(class="height-legend" font-size="11")");
    x += 190;
  }
  doc.text(
      100, kHeightPx - 12,
      "strip lines (a colour per strip, first and last photo named), x centre, shaded footprint "
      "(hull of the photo's points), red control, green ring check point",
      R"(font-size="10")");
}

}  // namespace

std::string block_layout(const models::AdjustmentResult& r, bool ray_fan) {
  const auto& block = r.block;
  const Plan plan = plan_of(block);
  const Positions p = positions_of(block, plan);
  std::vector<StripLine> lines = strip_lines(block, p);
  const std::vector<double> heights = group_heights(lines);
  const auto rays = drawable_rays(block, p);
  const std::size_t stride = ray_stride(rays.size());
  const std::size_t shown = ray_fan ? (rays.size() + stride - 1) / stride : 0;
  const Panel panel = fit({100, 50, kWidthPx - 130, kHeightPx - 130}, p.all);
  Document doc(
      kWidthPx, kHeightPx,
      fmt::format("Block layout: {} photos in {} strips at {} flying height{}, {} of {} tie rays",
                  block.photos.size(), lines.size(), heights.size(), heights.size() == 1 ? "" : "s",
                  shown, rays.size()));
  draw_footprints(doc, panel, block, p, lines);
  if (ray_fan) draw_ray_fan(doc, panel, p, rays);
  draw_strips(doc, panel, block, p, lines);
  draw_centres(doc, panel, p);
  draw_ground_points(doc, panel, block, p);
  draw_legend(doc, heights);
  const char* unit = plan.tangent ? "tangent plane" : "frame";
  doc.axes(panel, fmt::format("E (m, {})", unit), fmt::format("N (m, {})", unit));
  return doc.str();
}

}  // namespace alidade::io::svg
