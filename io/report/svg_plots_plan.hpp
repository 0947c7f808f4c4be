// What the plots of io/report/svg_plots.hpp share: their size, the strip
// colours, and the plan view of frame coordinates (E, N in utm and local
// frames; the tangent plane at the centroid of the photo centres for a
// geocentric block), photo centres and point positions from the block.
#pragma once

#include "alidade/io/report/svg_plots_canvas.hpp"
#include "alidade/models/block.hpp"

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace alidade::io::svg {

inline constexpr double kWidthPx = 960, kHeightPx = 760;

// A colour per strip, distinct for 12 strips, repeating after.
const char* strip_colour(std::size_t strip);

struct Plan {
  bool tangent = false;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero(), east = Eigen::Vector3d::UnitX(),
                  north = Eigen::Vector3d::UnitY();
  Eigen::Vector2d operator()(const Eigen::Vector3d& p) const {
    if (!tangent) return p.head<2>();
    const Eigen::Vector3d d = p - origin;
    return {d.dot(east), d.dot(north)};
  }
};

Plan plan_of(const models::Block& block);

std::optional<Eigen::Vector3d> photo_centre(const models::Photo& photo);
// A point's adjusted (approx) or given position; none for a tie point without one.
std::optional<Eigen::Vector3d> point_position(const models::Point& point);

// A panel fitted around `points` with a margin of 5 % and one scale on both axes.
Panel fit(Panel panel, const std::vector<Eigen::Vector2d>& points);

}  // namespace alidade::io::svg
