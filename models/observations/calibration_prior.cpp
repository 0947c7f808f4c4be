// The calibration prior (see calibration_prior.hpp).
#include "alidade/models/observations/calibration_prior.hpp"

#include "alidade/models/observations/observation_kind.hpp"
#include "alidade/models/parameters/parameter_catalogue.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>

namespace alidade::models {

namespace {

std::vector<int> sizes_checked(std::vector<int> block_sizes,
                               const std::vector<CalibrationPriorRow>& rows) {
  for ([[maybe_unused]] const CalibrationPriorRow& row : rows)
    assert(row.block >= 0 && row.block < static_cast<int>(block_sizes.size()) &&
           row.component >= 0 && row.component < block_sizes[row.block]);
  return block_sizes;
}

}  // namespace

CalibrationPriorModel::CalibrationPriorModel(std::vector<int> block_sizes,
                                             std::vector<CalibrationPriorRow> rows)
    : lsq::DynamicObservationModel(static_cast<int>(rows.size()),
                                   sizes_checked(std::move(block_sizes), rows),
                                   static_cast<int>(rows.size())),
      rows_(std::move(rows)) {}

bool CalibrationPriorModel::evaluate(const double* data, const double* const* blocks,
                                     double* residual, double* const* jacobians) const {
  const std::span<const int> sizes = block_sizes();
  const int m = residual_size();
  for (std::size_t k = 0; k < sizes.size(); ++k)
    if (jacobians && jacobians[k]) std::fill_n(jacobians[k], m * sizes[k], 0.0);
  for (int r = 0; r < m; ++r) {
    const CalibrationPriorRow& row = rows_[static_cast<std::size_t>(r)];
    residual[r] = blocks[row.block][row.component] - data[r];
    if (jacobians && jacobians[row.block])
      jacobians[row.block][r * sizes[static_cast<std::size_t>(row.block)] + row.component] = 1.0;
  }
  return true;
}

bool fix_names_parameter(std::string_view request, std::string_view parameter) {
  return parameter == request ||
         (parameter.starts_with(request) && parameter.size() > request.size() &&
          parameter[request.size()] == '.');
}

std::vector<int> calibration_prior_components(const Block& block) {
  std::vector<int> kept;
  if (!block.calibration || !block.calibration->weighted) return kept;
  const CalibrationCarryOver& carried = *block.calibration;
  for (std::size_t i = 0; i < carried.names.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    if (!(carried.covariance(k, k) > 0)) continue;
    const bool fixed = std::any_of(block.fixes.begin(), block.fixes.end(), [&](const auto& fix) {
      return fix_names_parameter(fix.name, carried.names[i]);
    });
    if (!fixed) kept.push_back(static_cast<int>(i));
  }
  return kept;
}

bool calibration_prior_weights(const Block& block, std::string_view name) {
  return calibration_prior_sigma(block, name).has_value();
}

std::optional<double> calibration_prior_sigma(const Block& block, std::string_view name) {
  if (!block.calibration || !block.calibration->weighted) return std::nullopt;
  for (const int i : calibration_prior_components(block))
    if (block.calibration->names[static_cast<std::size_t>(i)] == name)
      return std::sqrt(block.calibration->covariance(i, i));
  return std::nullopt;
}

}  // namespace alidade::models

// The description of the calibration prior (observation_kind.hpp): one
// observation (index 0) whose full set is the carried parameters
// (Block::calibration->names), of which it holds those
// calibration_prior_components() keeps; each reported in its parameter's
// unit; one group, `calibration`; never rejected by data snooping.
namespace alidade::models {
namespace {

const char* const kAuxiliary[] = {parameter_family(ParameterFamilyId::camera_brown).pattern,
                                  parameter_family(ParameterFamilyId::mount_lever).pattern,
                                  parameter_family(ParameterFamilyId::mount_boresight).pattern,
                                  parameter_family(ParameterFamilyId::mount_sync).pattern};

int carried_count(const Block& block) {
  return block.calibration ? static_cast<int>(block.calibration->names.size()) : 0;
}

std::string carried_name(const Block& block, int c) {
  return block.calibration->names[static_cast<std::size_t>(c)];
}

// The quantity of the carried parameter (models/parameters/parameter_catalogue.hpp).
NaturalUnit carried_unit(const Block& block, int c) {
  return quantity_of_parameter(block.calibration->names[static_cast<std::size_t>(c)])
      .value_or(Quantity::angle);
}

int none(const Block&, int) {
  return -1;
}

std::vector<int> observed(const Block& block, int index) {
  return index == 0 ? calibration_prior_components(block) : std::vector<int>{};
}

double carried_value(const Block& block, int, int c) {
  return block.calibration->values(c);
}

void set_carried_value(Block& block, int, int c, double value_si) {
  block.calibration->values(c) = value_si;
}

// One datum per row: the carried value of each component the prior holds.
int data_size(const Block& block, int index) {
  return static_cast<int>(observed(block, index).size());
}

std::string carried_covariance(const Block& block) {
  return "the covariance of " + block.calibration->file +
         " (calibration ... weighted), with its correlations";
}

}  // namespace

const ObservationKindInfo& calibration_prior_kind() {
  static const ObservationKindInfo info{.name = "calibration",
                                        .components = {},
                                        .unit = Quantity::length,  // unused: each component has its own (carried_unit)
                                        .quantity = ObservedQuantity::parameters,
                                        .group = "calibration",
                                        .auxiliary = kAuxiliary,
                                        .ray = false,
                                        .named_by_photo = false,
                                        .named_by_point = false,
                                        .photo = none,
                                        .point = none,
                                        .observed = observed,
                                        .observed_value = carried_value,
                                        .set_observed_value = set_carried_value,
                                        .data_size = data_size,
                                        .rejectable = false,
                                        .block_full_size = carried_count,
                                        .block_component_name = carried_name,
                                        .block_component_unit = carried_unit,
                                        .sigma_source = carried_covariance};
  return info;
}

}  // namespace alidade::models
