// Residuals of control and check points; see point_residuals.hpp.
#include "alidade/models/pipeline/point_residuals.hpp"

#include "alidade/models/observations/observation_kind.hpp"
#include "alidade/models/photogrammetry/collinearity.hpp"
#include "alidade/models/photogrammetry/forward_intersection.hpp"
#include "alidade/models/pipeline/adjustment_result.hpp"

#include <limits>
#include <string_view>
#include <unordered_map>
#include <vector>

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

// The entry of `points` of each point of the block (null for the others, the tie points).
std::vector<PointResiduals*> entries_by_point(const Block& block,
                                              std::vector<PointResiduals>& points) {
  std::unordered_map<std::string_view, PointResiduals*> by_id;
  for (PointResiduals& point : points) by_id.emplace(point.point, &point);
  std::vector<PointResiduals*> entries(block.points.size(), nullptr);
  for (std::size_t q = 0; q < block.points.size(); ++q)
    if (block.points[q].kind != PointKind::tie)
      if (const auto it = by_id.find(block.points[q].id); it != by_id.end())
        entries[q] = it->second;
  return entries;
}

// The entry of the point observation `o` refers to, or null.
PointResiduals* entry_of(const std::vector<PointResiduals*>& entries, const Block& block,
                         const ObservationResult& o) {
  const int q = describe(o.kind).point(block, o.index);
  return q >= 0 && static_cast<std::size_t>(q) < entries.size() ? entries[q] : nullptr;
}

}  // namespace

std::vector<PointResiduals> point_residuals(const AdjustmentResult& result) {
  const Block& block = result.block;
  std::vector<PointResiduals> out;
  const CheckPointRays check_rays(block);
  for (int q = 0; q < static_cast<int>(block.points.size()); ++q) {
    const Point& point = block.points[q];
    if (point.kind == PointKind::tie) continue;
    out.push_back({point.id, point.kind, Eigen::Vector3d::Constant(kNaN), {}});
    if (point.kind == PointKind::check) check_rays.add(q, out.back());
  }
  const std::vector<PointResiduals*> entries = entries_by_point(block, out);
  for (const ObservationResult& o : result.observations)
    if (PointResiduals* entry = entry_of(entries, block, o)) add_adjusted_ray(o, *entry);
  set_point_coordinate_residuals(result, out);
  return out;
}

void set_point_coordinate_residuals(const AdjustmentResult& result,
                                    std::vector<PointResiduals>& points) {
  const std::vector<PointResiduals*> entries = entries_by_point(result.block, points);
  for (const ObservationResult& o : result.observations) {
    if (describe(o.kind).quantity != ObservedQuantity::position) continue;
    PointResiduals* entry = entry_of(entries, result.block, o);
    if (!entry) continue;
    for (std::size_t c = 0; c < o.residual.size(); ++c)
      entry->residual_m[o.components[c]] = o.residual[c];
  }
  std::unordered_map<std::string_view, PointResiduals*> by_id;
  for (PointResiduals& point : points) by_id.emplace(point.point, &point);
  for (const CheckpointResult& checkpoint : result.checkpoints)
    if (const auto it = by_id.find(checkpoint.point); it != by_id.end())
      it->second->residual_m = -checkpoint.difference;
}

}  // namespace alidade::models
