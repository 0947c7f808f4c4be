// The kinds of observation of a block and one description of each: what the
// pipeline, result.json, residuals.csv, report.txt and the plots know of a
// kind, so that none of them names the kinds one by one.
//
// A kind's residual rows are components of its full set, in the order of
// that set (observed components only, docs/project-format.md):
//   image    x y                  image coordinates, reported in um
//   gps      X Y Z                antenna position, frame axes, in m
//   imu      roll pitch heading   attitude angles, in arcsec
//   control  X Y Z                ground point coordinates, frame axes, in m
//   calibration  the parameters carried by `calibration FILE weighted`
//                (Block::calibration->names, result.json names), each in
//                its parameter's unit: mm (c, x0, y0), mm^-n (Brown), um
//                (Ebner), m (lever arm), arcsec (boresight), s (sync)
// An observation of a kind is identified by an index into the block's
// vector of that kind: Block::images, ::gps, ::imu, or Block::points for
// control (one control observation per point); the calibration prior is
// one observation, index 0.
//
// The calibration prior's full set depends on the block: its size, names
// and units come from the block (full_size(block), component_name(block, c),
// unit_of(block, c)); the fixed sets of the other kinds need no block.
//
// A kind's observed values are the block's own (ImageObservation::xy_m,
// GpsObservation::position_m, ImuObservation::rph_rad, Point::given,
// CalibrationCarryOver::values); the description reads and sets them
// (observed_value, set_observed_value), so that re-linearising an
// observation (models/pipeline/observation_linearisation.hpp) names no kind.
//
// Adding a kind: its enumerator below, its description beside its model (in
// <name>_observation.cpp, declared at the end of this header), and one line
// in the registry at the end of this header. Only this header and the
// problem builder name the kinds one by one.
#pragma once

#include "alidade/models/parameters/quantity.hpp"

#include <Eigen/Core>

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace alidade::models {

struct Block;

enum class ObservationKind { image, gps, imu, control, calibration };

// The unit a report shows a kind's residuals, sigmas and MDBs in: the
// display unit of their quantity (um for image coordinates, m, arcsec),
// which io applies (io/report/display_units.hpp).
using NaturalUnit = Quantity;

// The quantity a kind's residuals are differences of; attitude is roll,
// pitch, heading of a photo (the attitude plot, io/report/svg_plots.hpp);
// parameters are auxiliary parameters observed directly (a prior).
enum class ObservedQuantity { image_coordinates, position, attitude, parameters };

struct ObservationKindInfo {
  const char* name;                         // "kind" in result.json, residuals.csv, report.txt
  std::span<const char* const> components;  // names of the full set, in residual order
  NaturalUnit unit;
  ObservedQuantity quantity;
  // Its variance-component groups are named `group` or `group.SUBGROUP`
  // (image.CAMERA: one group per camera).
  const char* group;
  // Auxiliary parameter blocks its model refers to besides the photo and
  // point blocks, as named in models/problem_builder.hpp (ID and SCOPE stand
  // for a mount's ID and the drift scope).
  std::span<const char* const> auxiliary;
  // Each observation is one ray to its point: a point needs two to be
  // determined, so data snooping never leaves it fewer.
  bool ray;
  // The IDs that name one observation of the kind, photo first (`alidade
  // explain KIND IDS`, the photo and point of an observation in result.json):
  // its photo, its point, both, or neither (one observation per block).
  bool named_by_photo;
  bool named_by_point;
  // The photo and the point (indices into the block) observation `index`
  // refers to; -1 where it has none or `index` is not an observation of the block.
  int (*photo)(const Block& block, int index);
  int (*point)(const Block& block, int index);
  // Indices in the full set of the residual rows of observation `index`, as
  // the problem builder keeps them.
  std::vector<int> (*observed)(const Block& block, int index);
  // The observed value (SI) of component `c` of the full set of observation
  // `index` as the block holds it: the value the kind's model subtracts in
  // the residual row of `c`. `index` is an observation of the block and `c`
  // one of observed(block, index).
  double (*observed_value)(const Block& block, int index, int c);
  // Replaces that value by `value_si`.
  void (*set_observed_value)(Block& block, int index, int c, double value_si);
  // The number of doubles of data the problem builder gives the model of
  // observation `index` (the model's data_size(), its data struct's kSize).
  int (*data_size)(const Block& block, int index);
  // For a position quantity: the observed frame coordinates (m) of
  // observation `index`, where a frame conversion takes its Jacobian; empty
  // for the other quantities or an index out of range.
  std::optional<Eigen::Vector3d> (*frame_position)(const Block& block, int index) = nullptr;
  // Whether data snooping may reject an observation of the kind (the
  // calibration prior: no, it is the whole carried calibration).
  bool rejectable = true;
  // A full set that depends on the block (the calibration prior): its size,
  // its component names and their units; null for a fixed set (`components`
  // and `unit`).
  int (*block_full_size)(const Block& block) = nullptr;
  std::string (*block_component_name)(const Block& block, int c) = nullptr;
  NaturalUnit (*block_component_unit)(const Block& block, int c) = nullptr;
  // Where the a priori sigmas of the kind's group come from when the block
  // gives them apart from the observation records and the sigma defaults
  // (the calibration prior: the carried covariance), for a block whose
  // problem has the group; null otherwise.
  std::string (*sigma_source)(const Block& block) = nullptr;

  int full_size() const { return static_cast<int>(components.size()); }
  // The name of component `c` of the full set; "?" out of range.
  const char* component_name(int c) const {
    return c >= 0 && c < full_size() ? components[static_cast<std::size_t>(c)] : "?";
  }
  // The same for the full set of `block`, and the unit of its component `c`.
  int full_size(const Block& block) const;
  std::string component_name(const Block& block, int c) const;
  NaturalUnit unit_of(const Block& block, int c) const;
};

// The description of `kind`.
const ObservationKindInfo& describe(ObservationKind kind);

// Every kind, in the order of the registry.
std::span<const ObservationKind> observation_kinds();

// The description of the kind whose observations make up the group named
// `group`; throws std::invalid_argument when no kind forms such a group.
const ObservationKindInfo& describe_group(std::string_view group);

// The kind's name: "image", "gps", "imu", "control" or "calibration".
inline const char* observation_kind_name(ObservationKind kind) {
  return describe(kind).name;
}

// The descriptions, each beside its model (<name>_observation.cpp).
const ObservationKindInfo& image_observation_kind();
const ObservationKindInfo& gps_observation_kind();
const ObservationKindInfo& imu_observation_kind();
const ObservationKindInfo& control_observation_kind();
const ObservationKindInfo& calibration_prior_kind();

struct ObservationKindRegistration {
  ObservationKind kind;
  const ObservationKindInfo& (*describe)();
};

// The registry: one line per kind, in the order the problem builder adds them.
inline constexpr ObservationKindRegistration kObservationKindRegistry[] = {
    {ObservationKind::image, image_observation_kind},
    {ObservationKind::gps, gps_observation_kind},
    {ObservationKind::imu, imu_observation_kind},
    {ObservationKind::control, control_observation_kind},
    {ObservationKind::calibration, calibration_prior_kind},
};

}  // namespace alidade::models
