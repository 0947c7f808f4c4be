// Residuals of control and check points; see point_residuals.hpp.
#include "models/pipeline/point_residuals.hpp"

#include "models/observations/observation_kind.hpp"
#include "models/photogrammetry/collinearity.hpp"
#include "models/photogrammetry/forward_intersection.hpp"
#include "models/pipeline/adjustment_result.hpp"

#include <limits>
#include <unordered_map>

namespace alidade::models {
namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

// A control point's ray, from the adjustment's observations.
void add_adjusted_ray(const ObservationResult& o, PointResiduals& point) {
  const ObservationKindInfo& kind = describe(o.kind);
  if (!kind.ray || kind.quantity != ObservedQuantity::image_coordinates) return;
  RayResidual ray{o.photo, Eigen::Vector2d::Constant(kNaN), o.rejected};
  for (std::size_t c = 0; c < o.residual.size(); ++c)
    ray.residual_m[o.components[c]] = o.residual[c];
  point.rays.push_back(std::move(ray));
}

// Check points are intersected from their rays in the photos with an
// orientation, as after the adjustment (models/photogrammetry/direct_georeferencing.hpp).
class CheckPointRays {
 public:
  explicit CheckPointRays(const Block& block) : block_(block), collinearity_(block) {
    for (const Photo& photo : block.photos) eo_.push_back(photo.eo);
    for (int i = 0; i < static_cast<int>(block.images.size()); ++i) {
      const int q = block.images[i].point;
      if (q >= 0 && block.points[q].kind == PointKind::check) images_[q].push_back(i);
    }
  }

  // The residuals of check point `q` at its intersection.
  void add(int q, PointResiduals& point) const {
    const auto found = images_.find(q);
    if (found == images_.end()) return;
    const std::vector<int>& images = found->second;
    const Intersection x = intersect_point(collinearity_, images, eo_);
    for (const int i : images) {
      const int photo = block_.images[i].photo;
      RayResidual ray{block_.photos[photo].id, Eigen::Vector2d::Constant(kNaN), false};
      if (x.point_m && eo_[photo])
        if (const auto v = collinearity_.residual(i, *eo_[photo], *x.point_m))
          ray.residual_m = v->residual_m;
      point.rays.push_back(std::move(ray));
    }
  }

 private:
  const Block& block_;
  BlockCollinearity collinearity_;
  std::vector<std::optional<ExteriorOrientation>> eo_;
  std::unordered_map<int, std::vector<int>> images_;  // check point -> its image observations
};

}  // namespace

std::vector<PointResiduals> point_residuals(const AdjustmentResult& result) {
  const Block& block = result.block;
  std::vector<PointResiduals> out;
  std::unordered_map<std::string, std::size_t> at;  // point ID -> entry of `out`
  const CheckPointRays check_rays(block);
  for (int q = 0; q < static_cast<int>(block.points.size()); ++q) {
    const Point& point = block.points[q];
    if (point.kind == PointKind::tie) continue;
    at.emplace(point.id, out.size());
    out.push_back({point.id, point.kind, Eigen::Vector3d::Constant(kNaN), {}});
    if (point.kind == PointKind::check) check_rays.add(q, out.back());
  }
  for (const ObservationResult& o : result.observations)
    if (const auto it = at.find(o.point); it != at.end()) add_adjusted_ray(o, out[it->second]);
  set_point_coordinate_residuals(result, out);
  return out;
}

void set_point_coordinate_residuals(const AdjustmentResult& result,
                                    std::vector<PointResiduals>& points) {
  std::unordered_map<std::string, PointResiduals*> by_id;
  for (PointResiduals& point : points) by_id.emplace(point.point, &point);
  for (const ObservationResult& o : result.observations) {
    const auto it = by_id.find(o.point);
    if (it == by_id.end() || describe(o.kind).quantity != ObservedQuantity::position) continue;
    for (std::size_t c = 0; c < o.residual.size(); ++c)
      it->second->residual_m[o.components[c]] = o.residual[c];
  }
  for (const CheckpointResult& checkpoint : result.checkpoints)
    if (const auto it = by_id.find(checkpoint.point); it != by_id.end())
      it->second->residual_m = -checkpoint.difference;
}

}  // namespace alidade::models
