// The precision summary; see precision_summary.hpp.
#include "alidade/models/pipeline/precision_summary.hpp"

#include "alidade/models/observations/observation_kind.hpp"
#include "alidade/models/pipeline/adjustment_result.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>
#include <unordered_map>

namespace alidade::models {
namespace {

struct Quantity {
  const char* name;
  const char* prefix;  // of the parameter names: photo.ID.C, point.ID.C
  std::array<const char*, 3> components;
};

constexpr std::array<Quantity, 3> kQuantities{{
    {"photo position", "photo.", {"X", "Y", "Z"}},
    {"photo attitude", "photo.", {"omega", "phi", "kappa"}},
    {"tie point", "point.", {"X", "Y", "Z"}},
}};

struct Accumulator {
  SigmaSummary summary;
  double sum = 0;
};

void add(Accumulator& a, double sigma, std::string_view id) {
  ++a.summary.count;
  a.sum += sigma;
  if (sigma > a.summary.largest) a.summary.largest = sigma, a.summary.worst = std::string(id);
}

// Whether point ID is a tie point; the components of one point come one
// after another, so its ID is looked up once for all three.
class TiePoints {
 public:
  explicit TiePoints(const Block& block) {
    kind_of_.reserve(block.points.size());
    for (const Point& point : block.points) kind_of_.emplace(point.id, point.kind);
  }
  bool tie(std::string_view id) {
    if (id != last_id_) {
      const auto kind = kind_of_.find(id);
      last_id_ = id;
      last_tie_ = kind != kind_of_.end() && kind->second == PointKind::tie;
    }
    return last_tie_;
  }

 private:
  std::unordered_map<std::string_view, PointKind> kind_of_;
  std::string_view last_id_;
  bool last_tie_ = false;
};

// The accumulator of parameter `name` (quantity q, component c: q * 3 + c)
// and its photo or point ID; -1 for the other parameters.
int accumulator_of(std::string_view name, std::string_view& id) {
  const std::size_t dot = name.rfind('.');
  if (dot == std::string_view::npos) return -1;
  const std::string_view component = name.substr(dot + 1);
  for (std::size_t q = 0; q < kQuantities.size(); ++q) {
    const std::string_view prefix = kQuantities[q].prefix;
    if (!name.starts_with(prefix) || dot <= prefix.size()) continue;
    for (std::size_t c = 0; c < 3; ++c)
      if (component == kQuantities[q].components[c]) {
        id = name.substr(prefix.size(), dot - prefix.size());
        return static_cast<int>(q * 3 + c);
      }
  }
  return -1;
}

std::vector<SigmaSummary> sigma_summaries(const AdjustmentResult& result) {
  TiePoints tie_points(result.block);
  std::vector<Accumulator> accumulators;
  for (const Quantity& quantity : kQuantities)
    for (const char* component : quantity.components)
      accumulators.push_back({{quantity.name, component, 0, 0, 0, {}}, 0});
  for (const ParameterResult& p : result.parameters) {
    if (p.state == ParameterState::fixed || p.auxiliary || !(p.sigma > 0)) continue;
    std::string_view id;
    const int k = accumulator_of(p.name, id);
    if (k < 0) continue;
    const bool point =
        std::string_view(kQuantities[static_cast<std::size_t>(k / 3)].prefix) == "point.";
    if (point && !tie_points.tie(id)) continue;
    add(accumulators[static_cast<std::size_t>(k)], p.sigma, id);
  }
  std::vector<SigmaSummary> out;
  for (Accumulator& a : accumulators) {
    if (a.summary.count == 0) continue;
    a.summary.mean = a.sum / a.summary.count;
    out.push_back(std::move(a.summary));
  }
  return out;
}

// Per group (the kind's report group) the active observation of the largest
// bar-delta0 among the controlled components, and the uncontrolled ones counted.
std::vector<GroupExternalReliability> external_reliability(const AdjustmentResult& result) {
  std::vector<GroupExternalReliability> groups;
  for (const ObservationResult& o : result.observations) {
    if (o.rejected) continue;
    const ObservationKindInfo& kind = describe(o.kind);
    auto group = std::find_if(groups.begin(), groups.end(),
                              [&](const auto& g) { return g.group == kind.group; });
    if (group == groups.end())
      group = groups.insert(groups.end(), GroupExternalReliability{kind.group, 0, {}, {}, {}, 0});
    for (std::size_t c = 0; c < o.external.size(); ++c) {
      if (!(o.redundancy[c] >= kMinControlledRedundancy)) {
        ++group->uncontrolled;
      } else if (std::isfinite(o.external[c]) && o.external[c] > group->largest) {
        group->largest = o.external[c];
        group->photo = o.photo;
        group->point = o.point;
        group->component = kind.component_name(result.block, o.components[c]);
      }
    }
  }
  return groups;
}

}  // namespace

PrecisionSummary summarise_precision(const AdjustmentResult& result) {
  PrecisionSummary out;
  out.sigmas = sigma_summaries(result);
  out.external = external_reliability(result);
  for (const auto& group : out.external)
    out.largest_external = std::max(out.largest_external, group.largest);
  for (const SigmaSummary& s : out.sigmas)
    if (s.quantity == std::string_view("tie point"))
      out.tie_points.push_back({"tie point " + s.component, out.largest_external * s.largest});
  for (const ParameterResult& p : result.parameters)
    if (p.auxiliary && p.state != ParameterState::fixed && p.sigma > 0)
      out.auxiliary.push_back({p.name, out.largest_external * p.sigma});
  return out;
}

}  // namespace alidade::models
