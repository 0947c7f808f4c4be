// The residual statistics of the last state; see last_state_summary.hpp.
#include "alidade/models/pipeline/last_state_summary.hpp"

#include "alidade/models/observations/observation_kind.hpp"
#include "alidade/models/pipeline/adjustment_result.hpp"

#include <algorithm>
#include <map>

namespace alidade::models {
namespace {

std::vector<KindLastState> kinds_of(const AdjustmentResult& result) {
  std::map<std::string, ComponentAccumulator> kinds;
  for (const ObservationResult& o : result.observations) {
    if (o.rejected) continue;
    ComponentAccumulator& kind = kinds[describe(o.kind).name];
    for (std::size_t c = 0; c < o.residual.size() && c < o.sigma.size(); ++c)
      kind.add(o.residual[c] / o.sigma[c]);
  }
  std::vector<KindLastState> out;
  for (const auto& [name, accumulator] : kinds) out.push_back({name, accumulator.statistics()});
  return out;
}

struct PhotoAccumulator {
  int rays = 0;
  ComponentAccumulator x, y, normalised;
};

std::vector<PhotoLastState> photos_of(const AdjustmentResult& result) {
  std::map<std::string, PhotoAccumulator> photos;
  for (const ObservationResult& o : result.observations) {
    if (!describe(o.kind).ray || o.rejected || o.photo.empty()) continue;
    PhotoAccumulator& p = photos[o.photo];
    ++p.rays;
    for (std::size_t c = 0; c < o.residual.size(); ++c) {
      (o.components[c] == 0 ? p.x : p.y).add(o.residual[c]);
      p.normalised.add(o.residual[c] / o.sigma[c]);
    }
  }
  std::vector<PhotoLastState> out;
  for (const auto& [id, p] : photos)
    out.push_back({id, p.rays, p.x.statistics(), p.y.statistics(), p.normalised.statistics()});
  std::sort(out.begin(), out.end(), [](const PhotoLastState& a, const PhotoLastState& b) {
    return a.normalised.rms > b.normalised.rms;
  });
  return out;
}

}  // namespace

LastStateSummary summarise_last_state(const AdjustmentResult& result) {
  const NaturalUnit* ray_unit = nullptr;
  for (const ObservationResult& o : result.observations)
    if (describe(o.kind).ray) {
      ray_unit = &describe(o.kind).unit;
      break;
    }
  return {kinds_of(result), photos_of(result), ray_unit};
}

}  // namespace alidade::models
