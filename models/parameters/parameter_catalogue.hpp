// The catalogue of parameter families: every kind of parameter block the
// problem builder creates, described once (docs/results.md, "Parameter
// names"). The builder names and starts the blocks from it, the project
// parser reads `estimate NAME sigma.NAME=` in its quantities, the reports
// take each parameter's quantity (and so its display unit) from it, and
// the observation kinds name the families their models refer to.
//
// A family's blocks are named by its pattern with the placeholder replaced
// by an ID (`mount.ID.lever` -> `mount.m1.lever`); a family without a
// placeholder has one block (`datum`). A component is named
// BLOCK.COMPONENT (`mount.m1.lever.x`, `datum.shift.x`). IDs may hold dots:
// a name is matched against a family by the pattern's text before and after
// the placeholder and by the component's name, never by counted lengths.
//
// A name (`estimate`, `fix`, `sigma.NAME=`) denotes one component, a whole
// block (`mount.m1.lever`, `photo.1001`) or the components of a block whose
// names share a first part (`datum.shift`: shift.x shift.y shift.z). A
// block named whole is accepted only where one family (with more than one
// component) has it: `camera.ID` is Brown's or Ebner's set, so cameras are
// named per parameter.
//
// Auxiliary families are created by the builder from the block
// (`instances`, `start`) and their estimates written back (`store`); photos
// and points are its own loops (approximations, Schur elimination) and only
// named here.
//
// Adding a family: its enumerator in ParameterFamilyId and its entry in
// kParameterCatalogue (parameter_catalogue.cpp), see docs/architecture.md.
#pragma once

#include "alidade/models/block.hpp"
#include "alidade/models/parameters/quantity.hpp"

#include <array>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace alidade::models {

struct ParameterComponentInfo {
  std::string_view name;  // "x", "omega", "shift.x", ...
  Quantity quantity;
};

// Who a family's blocks belong to: families of one owner are created
// together, instance by instance (mount m1: lever, boresight, sync; then m2).
enum class ParameterOwner { photo, point, camera, mount, gps_drift, imu_drift, datum };

enum class ParameterFamilyId {
  photo,
  point,
  camera_brown,
  camera_ebner,
  mount_lever,
  mount_boresight,
  mount_sync,
  gps_drift_shift,
  gps_drift_velocity,
  imu_drift_offset,
  imu_drift_rate,
  datum,
};

// The start of one auxiliary block: its values (SI) and which components
// start free; nullopt where the owner's instance has no block of the family
// (an Ebner camera has no Brown block).
struct ParameterStart {
  std::vector<double> values;
  std::vector<bool> free;
};

struct ParameterFamily {
  ParameterFamilyId id;
  const char* pattern;           // block name with the placeholder, e.g. "mount.ID.lever"
  std::string_view placeholder;  // "ID", "SCOPE", or "" for a family of one block
  ParameterOwner owner;
  std::span<const ParameterComponentInfo> components;
  // Auxiliary families: the owner's instance IDs in the block (cameras,
  // mounts, drift scopes: models/drift_reference.hpp), whether its blocks
  // are reported (a drift without its record is not), and the start of the
  // block of instance `k`. Null for photos and points.
  std::vector<std::string> (*instances)(const Block& block) = nullptr;
  bool (*reported)(const Block& block) = nullptr;
  std::optional<ParameterStart> (*start)(const Block& block, int k) = nullptr;
  // Writes the adjusted values of instance `k`'s block back into the block
  // (cameras and mounts); null where the block holds no values (drifts, datum).
  void (*store)(Block& block, int k, std::span<const double> values) = nullptr;

  bool auxiliary() const { return instances != nullptr; }
  int size() const { return static_cast<int>(components.size()); }
  // The block name of instance `id` (ignored without a placeholder).
  std::string block_name(std::string_view instance_id) const;
  // The instance ID of `block_name` ("" without a placeholder); nullopt when
  // the name is not a block name of the family.
  std::optional<std::string_view> instance_of(std::string_view block_name) const;
  // The component names, for lsq::Problem::add_block (shared by every block).
  const std::shared_ptr<const std::vector<std::string>>& component_names() const;
};

// Every family, in the order of ParameterFamilyId (the builder's order of blocks).
std::span<const ParameterFamily> parameter_catalogue();
const ParameterFamily& parameter_family(ParameterFamilyId id);

// One component a parameter name denotes, with the text that completes the
// name to the component's full name ("" when the name is the component's).
struct NamedComponent {
  const ParameterFamily* family;
  int component;           // index in family->components
  std::string completion;  // e.g. ".x" for `mount.m1.lever`
  std::string instance;    // the block's instance ID, e.g. "m1" ("" without a placeholder)
};

// The components `name` denotes (see the header comment); empty when it has
// none of the catalogue's forms.
std::vector<NamedComponent> named_components(std::string_view name);

// The quantity of the one component `name` denotes; nullopt when it denotes
// none or several.
std::optional<Quantity> quantity_of_parameter(std::string_view name);

}  // namespace alidade::models
