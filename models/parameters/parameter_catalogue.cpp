// The parameter families (see parameter_catalogue.hpp).
#include "alidade/models/parameters/parameter_catalogue.hpp"

#include "alidade/models/drift_reference.hpp"

#include <algorithm>
#include <memory>

namespace alidade::models {
namespace {

using Q = Quantity;
using C = ParameterComponentInfo;

constexpr C kPhoto[] = {{"X", Q::length},    {"Y", Q::length},  {"Z", Q::length},
                        {"omega", Q::angle}, {"phi", Q::angle}, {"kappa", Q::angle}};
constexpr C kPoint[] = {{"X", Q::length}, {"Y", Q::length}, {"Z", Q::length}};
constexpr C kBrown[] = {{"c", Q::image_length}, {"x0", Q::image_length}, {"y0", Q::image_length},
                        {"k1", Q::per_image_2}, {"k2", Q::per_image_4},  {"k3", Q::per_image_6},
                        {"p1", Q::per_image_1}, {"p2", Q::per_image_1}};
constexpr C kEbner[] = {
    {"c", Q::image_length},       {"x0", Q::image_length},      {"y0", Q::image_length},
    {"b1", Q::image_correction},  {"b2", Q::image_correction},  {"b3", Q::image_correction},
    {"b4", Q::image_correction},  {"b5", Q::image_correction},  {"b6", Q::image_correction},
    {"b7", Q::image_correction},  {"b8", Q::image_correction},  {"b9", Q::image_correction},
    {"b10", Q::image_correction}, {"b11", Q::image_correction}, {"b12", Q::image_correction}};
constexpr C kLever[] = {{"x", Q::length}, {"y", Q::length}, {"z", Q::length}};
constexpr C kBoresight[] = {{"omega", Q::angle}, {"phi", Q::angle}, {"kappa", Q::angle}};
constexpr C kSync[] = {{"sync", Q::time}};
constexpr C kGpsShift[] = {{"x", Q::length}, {"y", Q::length}, {"z", Q::length}};
constexpr C kGpsVelocity[] = {{"x", Q::velocity}, {"y", Q::velocity}, {"z", Q::velocity}};
constexpr C kImuOffset[] = {{"roll", Q::angle}, {"pitch", Q::angle}, {"heading", Q::angle}};
constexpr C kImuRate[] = {
    {"roll", Q::angular_rate}, {"pitch", Q::angular_rate}, {"heading", Q::angular_rate}};
constexpr C kDatum[] = {{"shift.x", Q::length},  {"shift.y", Q::length},   {"shift.z", Q::length},
                        {"scale", Q::scale},     {"rotation.x", Q::angle}, {"rotation.y", Q::angle},
                        {"rotation.z", Q::angle}};

// ---- instances and starts of the auxiliary families -------------------------

std::vector<std::string> camera_ids(const Block& block) {
  std::vector<std::string> ids;
  for (const Camera& camera : block.cameras) ids.push_back(camera.id);
  return ids;
}

std::vector<std::string> mount_ids(const Block& block) {
  std::vector<std::string> ids;
  for (const Mount& mount : block.mounts) ids.push_back(mount.id);
  return ids;
}

std::vector<std::string> gps_drift_scopes(const Block& block) {
  return drift_scope_names(block, block.gps_drift.scope, block.gps_drift.where);
}

std::vector<std::string> imu_drift_scopes(const Block& block) {
  return drift_scope_names(block, block.imu_drift.scope, block.imu_drift.where);
}

std::vector<std::string> one_block(const Block&) {
  return {""};
}

bool always(const Block&) {
  return true;
}
bool gps_drift_used(const Block& block) {
  return block.gps_drift.scope != DriftScope::none;
}
bool imu_drift_used(const Block& block) {
  return block.imu_drift.scope != DriftScope::none;
}
bool datum_used(const Block& block) {
  return block.datum.shift || block.datum.scale || block.datum.rotation;
}

// Held fixed at `values`.
ParameterStart held(std::vector<double> values) {
  const std::size_t n = values.size();
  return {std::move(values), std::vector<bool>(n, false)};
}

std::optional<ParameterStart> brown_start(const Block& block, int k) {
  const Camera& camera = block.cameras[static_cast<std::size_t>(k)];
  if (camera.calibration != CalibrationModel::brown) return std::nullopt;
  return held(
      {camera.c, camera.x0, camera.y0, camera.k1, camera.k2, camera.k3, camera.p1, camera.p2});
}

std::optional<ParameterStart> ebner_start(const Block& block, int k) {
  const Camera& camera = block.cameras[static_cast<std::size_t>(k)];
  if (camera.calibration == CalibrationModel::brown) return std::nullopt;
  std::vector<double> v{camera.c, camera.x0, camera.y0};
  v.insert(v.end(), camera.ebner.begin(), camera.ebner.end());
  return held(std::move(v));
}

std::optional<ParameterStart> lever_start(const Block& block, int k) {
  const Eigen::Vector3d& a = block.mounts[static_cast<std::size_t>(k)].lever_m_camera;
  return held({a.x(), a.y(), a.z()});
}

std::optional<ParameterStart> boresight_start(const Block& block, int k) {
  const Eigen::Vector3d& b = block.mounts[static_cast<std::size_t>(k)].boresight_rad;
  return held({b.x(), b.y(), b.z()});
}

std::optional<ParameterStart> sync_start(const Block& block, int k) {
  return held({block.mounts[static_cast<std::size_t>(k)].sync_s});
}

void store_brown(Block& block, int k, std::span<const double> v) {
  Camera& camera = block.cameras[static_cast<std::size_t>(k)];
  camera.c = v[0], camera.x0 = v[1], camera.y0 = v[2];
  camera.k1 = v[3], camera.k2 = v[4], camera.k3 = v[5], camera.p1 = v[6], camera.p2 = v[7];
}

void store_ebner(Block& block, int k, std::span<const double> v) {
  Camera& camera = block.cameras[static_cast<std::size_t>(k)];
  camera.c = v[0], camera.x0 = v[1], camera.y0 = v[2];
  std::copy(v.begin() + 3, v.end(), camera.ebner.begin());
}

void store_lever(Block& block, int k, std::span<const double> v) {
  block.mounts[static_cast<std::size_t>(k)].lever_m_camera = Eigen::Vector3d(v[0], v[1], v[2]);
}

void store_boresight(Block& block, int k, std::span<const double> v) {
  block.mounts[static_cast<std::size_t>(k)].boresight_rad = Eigen::Vector3d(v[0], v[1], v[2]);
}

void store_sync(Block& block, int k, std::span<const double> v) {
  block.mounts[static_cast<std::size_t>(k)].sync_s = v[0];
}

// Zero, each component free where `free(c)` holds.
template <class Free>
ParameterStart at_zero(int size, Free free) {
  ParameterStart start{std::vector<double>(static_cast<std::size_t>(size), 0.0),
                       std::vector<bool>(static_cast<std::size_t>(size), false)};
  for (int c = 0; c < size; ++c) start.free[static_cast<std::size_t>(c)] = free(c);
  return start;
}

std::optional<ParameterStart> gps_shift_start(const Block& block, int) {
  return at_zero(3, [&](int) { return block.gps_drift.shift; });
}
std::optional<ParameterStart> gps_velocity_start(const Block& block, int) {
  return at_zero(3, [&](int) { return block.gps_drift.velocity; });
}
std::optional<ParameterStart> imu_offset_start(const Block& block, int) {
  const ImuDrift& d = block.imu_drift;
  return at_zero(3, [&](int c) { return d.offset && d.angles[static_cast<std::size_t>(c)]; });
}
std::optional<ParameterStart> imu_rate_start(const Block& block, int) {
  const ImuDrift& d = block.imu_drift;
  return at_zero(3, [&](int c) { return d.rate && d.angles[static_cast<std::size_t>(c)]; });
}
std::optional<ParameterStart> datum_start(const Block& block, int) {
  const DatumTransfer& d = block.datum;
  return at_zero(7, [&](int c) {
    return kDatum[c].quantity == Q::length  ? d.shift
           : kDatum[c].quantity == Q::scale ? d.scale
                                            : d.rotation;
  });
}

using O = ParameterOwner;
using F = ParameterFamilyId;

// The catalogue, in the order of ParameterFamilyId; families of one owner
// adjacent.
constexpr ParameterFamily kCatalogue[] = {
    {F::photo, "photo.ID", "ID", O::photo, kPhoto},
    {F::point, "point.ID", "ID", O::point, kPoint},
    {F::camera_brown, "camera.ID", "ID", O::camera, kBrown, camera_ids, always, brown_start,
     store_brown},
    {F::camera_ebner, "camera.ID", "ID", O::camera, kEbner, camera_ids, always, ebner_start,
     store_ebner},
    {F::mount_lever, "mount.ID.lever", "ID", O::mount, kLever, mount_ids, always, lever_start,
     store_lever},
    {F::mount_boresight, "mount.ID.boresight", "ID", O::mount, kBoresight, mount_ids, always,
     boresight_start, store_boresight},
    {F::mount_sync, "mount.ID", "ID", O::mount, kSync, mount_ids, always, sync_start, store_sync},
    {F::gps_drift_shift, "gps_drift.SCOPE.shift", "SCOPE", O::gps_drift, kGpsShift,
     gps_drift_scopes, gps_drift_used, gps_shift_start},
    {F::gps_drift_velocity, "gps_drift.SCOPE.velocity", "SCOPE", O::gps_drift, kGpsVelocity,
     gps_drift_scopes, gps_drift_used, gps_velocity_start},
    {F::imu_drift_offset, "imu_drift.SCOPE.offset", "SCOPE", O::imu_drift, kImuOffset,
     imu_drift_scopes, imu_drift_used, imu_offset_start},
    {F::imu_drift_rate, "imu_drift.SCOPE.rate", "SCOPE", O::imu_drift, kImuRate, imu_drift_scopes,
     imu_drift_used, imu_rate_start},
    {F::datum, "datum", "", O::datum, kDatum, one_block, datum_used, datum_start},
};

constexpr bool in_order() {
  for (std::size_t i = 0; i < std::size(kCatalogue); ++i)
    if (static_cast<std::size_t>(kCatalogue[i].id) != i) return false;
  return true;
}
static_assert(in_order(), "kCatalogue follows the order of ParameterFamilyId");

// The pattern's text before and after the placeholder.
struct PatternParts {
  std::string_view before, after;
};

PatternParts parts_of(const ParameterFamily& family) {
  const std::string_view pattern = family.pattern;
  if (family.placeholder.empty()) return {pattern, {}};
  const auto at = pattern.find(family.placeholder);
  return {pattern.substr(0, at), pattern.substr(at + family.placeholder.size())};
}

// The components of `family`'s block `block_name` whose name is `part`, or
// starts with `part.` (all for an empty part); none when `block_name` is not
// one of the family's.
std::vector<NamedComponent> members(const ParameterFamily& family, std::string_view block_name,
                                    std::string_view part) {
  std::vector<NamedComponent> found;
  const auto instance = family.instance_of(block_name);
  if (!instance) return found;
  for (int c = 0; c < family.size(); ++c) {
    const std::string_view component = family.components[static_cast<std::size_t>(c)].name;
    if (component == part)
      found.push_back({&family, c, "", std::string(*instance)});
    else if (part.empty())
      found.push_back({&family, c, std::string(".").append(component), std::string(*instance)});
    else if (component.size() > part.size() && component.starts_with(part) &&
             component[part.size()] == '.')
      found.push_back(
          {&family, c, std::string(component.substr(part.size())), std::string(*instance)});
  }
  return found;
}

// `name` as BLOCK.COMPONENT of some family, in the catalogue's order.
std::vector<NamedComponent> as_component(std::string_view name) {
  for (const ParameterFamily& family : kCatalogue)
    for (const ParameterComponentInfo& component : family.components) {
      const std::size_t n = component.name.size();
      if (name.size() <= n + 1 || !name.ends_with(component.name) ||
          name[name.size() - n - 1] != '.')
        continue;
      auto found = members(family, name.substr(0, name.size() - n - 1), component.name);
      if (!found.empty()) return {found.front()};
    }
  return {};
}

// `name` as BLOCK or BLOCK.PART (PART the first part of component names), in
// exactly one family with more than one component.
std::vector<NamedComponent> as_group(std::string_view name) {
  std::vector<NamedComponent> found;
  int families = 0;
  for (const ParameterFamily& family : kCatalogue) {
    if (family.size() < 2) continue;
    std::vector<NamedComponent> in_family = members(family, name, {});
    for (std::size_t dot = name.find('.'); in_family.empty() && dot != std::string_view::npos;
         dot = name.find('.', dot + 1))
      in_family = members(family, name.substr(0, dot), name.substr(dot + 1));
    if (in_family.empty()) continue;
    ++families;
    found = std::move(in_family);
  }
  return families == 1 ? found : std::vector<NamedComponent>{};
}

}  // namespace

std::string ParameterFamily::block_name(std::string_view instance_id) const {
  const PatternParts parts = parts_of(*this);
  if (placeholder.empty()) return std::string(parts.before);
  return std::string(parts.before).append(instance_id).append(parts.after);
}

std::optional<std::string_view> ParameterFamily::instance_of(std::string_view block_name) const {
  const PatternParts parts = parts_of(*this);
  if (placeholder.empty())
    return block_name == parts.before ? std::optional<std::string_view>("") : std::nullopt;
  if (block_name.size() <= parts.before.size() + parts.after.size() ||
      !block_name.starts_with(parts.before) || !block_name.ends_with(parts.after))
    return std::nullopt;
  return block_name.substr(parts.before.size(),
                           block_name.size() - parts.before.size() - parts.after.size());
}

const std::shared_ptr<const std::vector<std::string>>& ParameterFamily::component_names() const {
  static const auto kNames = [] {
    std::vector<std::shared_ptr<const std::vector<std::string>>> names;
    for (const ParameterFamily& family : kCatalogue) {
      std::vector<std::string> list;
      for (const C& component : family.components) list.emplace_back(component.name);
      names.push_back(std::make_shared<const std::vector<std::string>>(std::move(list)));
    }
    return names;
  }();
  return kNames[static_cast<std::size_t>(id)];
}

std::span<const ParameterFamily> parameter_catalogue() {
  return kCatalogue;
}

const ParameterFamily& parameter_family(ParameterFamilyId id) {
  return kCatalogue[static_cast<std::size_t>(id)];
}

std::vector<NamedComponent> named_components(std::string_view name) {
  std::vector<NamedComponent> found = as_component(name);
  return found.empty() ? as_group(name) : found;
}

std::optional<Quantity> quantity_of_parameter(std::string_view name) {
  const std::vector<NamedComponent> found = named_components(name);
  if (found.size() != 1) return std::nullopt;
  return found[0].family->components[static_cast<std::size_t>(found[0].component)].quantity;
}

}  // namespace alidade::models
