// The plots' plan view; see svg_plots_plan.hpp.
#include "alidade/io/report/svg_plots_plan.hpp"

#include <Eigen/Geometry>

#include <iterator>

namespace alidade::io::svg {

const char* strip_colour(std::size_t strip) {
  static const char* const kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd",
                                         "#ff7f0e", "#8c564b", "#e377c2", "#17becf",
                                         "#bcbd22", "#7f7f7f", "#393b79", "#637939"};
  return kColours[strip % std::size(kColours)];
}

std::optional<Eigen::Vector3d> photo_centre(const models::Photo& photo) {
  if (!photo.eo) return std::nullopt;
  return Eigen::Vector3d((*photo.eo)[0], (*photo.eo)[1], (*photo.eo)[2]);
}

std::optional<Eigen::Vector3d> point_position(const models::Point& point) {
  if (point.approx) return *point.approx;
  if (point.kind != models::PointKind::tie) return point.given;
  return std::nullopt;
}

Plan plan_of(const models::Block& block) {
  Plan plan;
  if (block.frame.kind != models::FrameKind::geocentric) return plan;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (const auto& photo : block.photos)
    if (const auto c = photo_centre(photo)) sum += *c, ++n;
  if (n == 0 || sum.norm() == 0) return plan;
  plan.tangent = true;
  plan.origin = sum / n;
  const Eigen::Vector3d up = plan.origin.normalized();
  plan.east = Eigen::Vector3d::UnitZ().cross(up);
  if (plan.east.norm() < 1e-9) plan.east = Eigen::Vector3d::UnitX();
  plan.east.normalize();
  plan.north = up.cross(plan.east);
  return plan;
}

Panel fit(Panel panel, const std::vector<Eigen::Vector2d>& points) {
  if (points.empty()) return panel;
  Eigen::Vector2d lo = points.front(), hi = points.front();
  for (const auto& p : points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const Eigen::Vector2d pad = ((hi - lo) * 0.05).cwiseMax(Eigen::Vector2d::Constant(1.0));
  panel.x0 = lo.x() - pad.x(), panel.x1 = hi.x() + pad.x();
  panel.y0 = lo.y() - pad.y(), panel.y1 = hi.y() + pad.y();
  panel.equal_scale();
  return panel;
}

}  // namespace alidade::io::svg
