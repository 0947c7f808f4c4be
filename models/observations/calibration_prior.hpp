// The calibration prior: the auxiliary parameters a `calibration FILE
// weighted` record carries (Block::calibration, docs/project-format.md),
// observed directly with the full covariance of the stored result,
//
//   residual = x[carried] - x_cal,   Sigma = sigma0_cal^2 Q_cal
//
// computed minus observed: x the current values of the carried components,
// x_cal their stored estimates, Sigma_cal the stored result's sigma0^2 times
// its auxiliary cofactor matrix (io/project/calibration_carry_over.hpp), in
// the parameters' SI units (m, rad, s; Brown coefficients in m^-n). One
// observation touches every carried parameter block at once (camera.ID,
// mount.ID.lever, mount.ID.boresight, mount.ID) so that the correlations
// between them enter the adjustment.
//
// The prior holds the carried components with a positive stored variance
// that no `fix` request names: a parameter the calibration held fixed (zero
// row) stays fixed at its carried value, as does one the production block
// holds by `fix NAME` (a carried name, or a prefix of it followed by a dot).
#pragma once

#include <optional>

#include "alidade/lsq/observation_model.hpp"
#include "alidade/models/block.hpp"

#include <string_view>
#include <vector>

namespace alidade::models {

// Row r of the residual: component `component` of the observation's block
// `block` (an index into the blocks the observation touches).
struct CalibrationPriorRow {
  int block = 0;
  int component = 0;
};

// Data (one per row): the carried values x_cal, SI.
class CalibrationPriorModel final : public lsq::DynamicObservationModel {
 public:
  CalibrationPriorModel(std::vector<int> block_sizes, std::vector<CalibrationPriorRow> rows);

  std::string kind() const override { return "calibration"; }
  bool evaluate(const double* data, const double* const* blocks, double* residual,
                double* const* jacobians) const override;

 private:
  std::vector<CalibrationPriorRow> rows_;
};

// The components of Block::calibration->names the prior holds (indices in
// ascending order); empty without a weighted calibration.
std::vector<int> calibration_prior_components(const Block& block);

// Whether the prior weights the parameter `name` (a result.json name): the
// reports call it weighted, though it is free in lsq (the prior is an
// observation).
bool calibration_prior_weights(const Block& block, std::string_view name);

// The a priori sigma the prior gives the parameter `name` (the square root
// of its carried variance, SI); nullopt when the prior does not weight it.
std::optional<double> calibration_prior_sigma(const Block& block, std::string_view name);

// Whether a `fix` request's name denotes the carried parameter `parameter`.
bool fix_names_parameter(std::string_view request, std::string_view parameter);

}  // namespace alidade::models
