// The drift rules (see drift_reference.hpp).
#include "alidade/models/drift_reference.hpp"

#include "alidade/models/input_error.hpp"

#include <algorithm>
#include <limits>

namespace alidade::models {

std::vector<std::string> drift_scope_names(const Block& block, DriftScope scope,
                                           const SourceLocation& where) {
  if (scope != DriftScope::strip) return {"block"};
  if (drift_scope_lacks_strips(block, scope))
    throw InputError(where, "drifts per strip, but no strip is declared");
  std::vector<std::string> names;
  for (const Strip& strip : block.strips) names.push_back(strip.id);
  return names;
}

bool drift_scope_lacks_strips(const Block& block, DriftScope scope) {
  return scope == DriftScope::strip && block.strips.empty();
}

void resolve_strip_reference_times(Block& block) {
  auto& strips = block.strips;
  std::vector<double> earliest(strips.size(), std::numeric_limits<double>::infinity());
  std::vector<double> sum(strips.size(), 0.0);
  std::vector<std::size_t> count(strips.size(), 0);
  for (const Photo& photo : block.photos) {
    if (photo.strip < 0) continue;
    const auto s = static_cast<std::size_t>(photo.strip);
    earliest[s] = std::min(earliest[s], photo.t_s);
    sum[s] += photo.t_s;
    ++count[s];
  }
  for (std::size_t s = 0; s < strips.size(); ++s) {
    if (count[s] == 0) throw InputError(strips[s].where, "strip has no photos", strips[s].id);
    if (strips[s].t0_mode == StripT0::first) strips[s].t0_s = earliest[s];
    if (strips[s].t0_mode == StripT0::mean) strips[s].t0_s = sum[s] / static_cast<double>(count[s]);
  }
}

DriftReference::DriftReference(const Block& block) : block_(block) {
  if (block.photos.empty()) return;
  double sum = 0;
  for (const Photo& photo : block.photos) sum += photo.t_s;
  block_t0_s_ = sum / static_cast<double>(block.photos.size());
}

int DriftReference::scope_index(DriftScope scope, const Photo& photo,
                                const SourceLocation& where) const {
  if (scope != DriftScope::strip) return 0;
  if (photo.strip < 0)
    throw InputError(where, "drifts are per strip, but the photo belongs to no strip", photo.id);
  return photo.strip;
}

double DriftReference::t0_s(DriftScope scope, const Photo& photo) const {
  if (scope == DriftScope::strip) return block_.strips[static_cast<std::size_t>(photo.strip)].t0_s;
  if (scope == DriftScope::block) return block_t0_s_;
  return 0.0;
}

double DriftReference::elapsed_s(DriftScope scope, const Photo& photo) const {
  return photo.t_s - t0_s(scope, photo);
}

}  // namespace alidade::models
