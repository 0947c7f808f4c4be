// Ground control observation model (see control_observation.hpp).
#include "alidade/models/observations/control_observation.hpp"

#include "alidade/models/block.hpp"
#include "alidade/models/observations/observation_kind.hpp"

#include <cassert>

namespace alidade::models {

namespace {

int count(const std::array<bool, 3>& observed) {
  return int(observed[0]) + int(observed[1]) + int(observed[2]);
}

}  // namespace

ControlObservationModel::ControlObservationModel(std::array<bool, 3> observed)
    : lsq::DynamicObservationModel(count(observed), {3}, kDataSize), observed_(observed) {
  assert(count(observed) > 0);
}

bool ControlObservationModel::evaluate(const double* data, const double* const* blocks,
                                       double* residual, double* const* jacobians) const {
  const bool want_jacobian = jacobians && jacobians[0];
  int row = 0;
  for (int axis = 0; axis < 3; ++axis) {
    if (!observed_[axis]) continue;
    residual[row] = blocks[0][axis] - data[ControlObservationData::kGivenOffset + axis];
    if (want_jacobian)
      for (int c = 0; c < 3; ++c) jacobians[0][row * 3 + c] = c == axis ? 1.0 : 0.0;
    ++row;
  }
  return true;
}

}  // namespace alidade::models

// The description of control observations (observation_kind.hpp): the given
// coordinates X, Y, Z of a control point (models/observations/control_observation.hpp),
// those observed and not held fixed (sigma 0), reported in m; one group. The
// index of a control observation is its point's index.
namespace alidade::models {
namespace {

constexpr const char* kComponents[] = {"X", "Y", "Z"};

bool is_point(const Block& block, int index) {
  return index >= 0 && index < static_cast<int>(block.points.size());
}

int no_photo(const Block&, int) {
  return -1;
}

int point_of(const Block& block, int index) {
  return is_point(block, index) ? index : -1;
}

std::optional<Eigen::Vector3d> given_coordinates(const Block& block, int index) {
  if (!is_point(block, index)) return std::nullopt;
  return block.points[static_cast<std::size_t>(index)].given;
}

std::vector<int> observed(const Block& block, int index) {
  std::vector<int> components;
  if (!is_point(block, index)) return components;
  const Point& point = block.points[static_cast<std::size_t>(index)];
  for (int c = 0; c < 3; ++c)
    if (point.observed[c] && point.sigma_m[c] != 0) components.push_back(c);
  return components;
}

double given_coordinate(const Block& block, int index, int c) {
  return block.points[static_cast<std::size_t>(index)].given[c];
}

void set_given_coordinate(Block& block, int index, int c, double value_m) {
  block.points[static_cast<std::size_t>(index)].given[c] = value_m;
}

int data_size(const Block&, int) {
  return ControlObservationData::kSize;
}

}  // namespace

const ObservationKindInfo& control_observation_kind() {
  static const ObservationKindInfo info{.name = "control",
                                        .components = kComponents,
                                        .unit = Quantity::length,
                                        .quantity = ObservedQuantity::position,
                                        .group = "control",
                                        .auxiliary = {},
                                        .ray = false,
                                        .named_by_photo = false,
                                        .named_by_point = true,
                                        .photo = no_photo,
                                        .point = point_of,
                                        .observed = observed,
                                        .observed_value = given_coordinate,
                                        .set_observed_value = set_given_coordinate,
                                        .data_size = data_size,
                                        .frame_position = given_coordinates};
  return info;
}

}  // namespace alidade::models
