// The registry of observation kinds (see observation_kind.hpp).
#include "alidade/models/observations/observation_kind.hpp"

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace alidade::models {
namespace {

constexpr auto kKinds = [] {
  std::array<ObservationKind, std::size(kObservationKindRegistry)> kinds{};
  for (std::size_t k = 0; k < kinds.size(); ++k) kinds[k] = kObservationKindRegistry[k].kind;
  return kinds;
}();

// Whether `group` is `prefix` or `prefix.SUBGROUP`.
bool names_group(std::string_view group, std::string_view prefix) {
  return group.starts_with(prefix) &&
         (group.size() == prefix.size() || group[prefix.size()] == '.');
}

}  // namespace

int ObservationKindInfo::full_size(const Block& block) const {
  return block_full_size ? block_full_size(block) : full_size();
}

std::string ObservationKindInfo::component_name(const Block& block, int c) const {
  if (!block_component_name) return component_name(c);
  return c >= 0 && c < full_size(block) ? block_component_name(block, c) : "?";
}

NaturalUnit ObservationKindInfo::unit_of(const Block& block, int c) const {
  return block_component_unit && c >= 0 && c < full_size(block) ? block_component_unit(block, c)
                                                                : unit;
}

const ObservationKindInfo& describe(ObservationKind kind) {
  for (const ObservationKindRegistration& registration : kObservationKindRegistry)
    if (registration.kind == kind) return registration.describe();
  throw std::logic_error("observation kind " + std::to_string(static_cast<int>(kind)) +
                         " is not registered");
}

std::span<const ObservationKind> observation_kinds() {
  return kKinds;
}

const ObservationKindInfo& describe_group(std::string_view group) {
  for (const ObservationKindRegistration& registration : kObservationKindRegistry) {
    const ObservationKindInfo& info = registration.describe();
    if (names_group(group, info.group)) return info;
  }
  throw std::invalid_argument("no kind of observation forms the group " + std::string(group));
}

}  // namespace alidade::models
