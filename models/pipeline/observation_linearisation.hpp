// One observation of a finished adjustment re-linearised at the adjusted
// parameters (models/pipeline/adjusted_state.hpp): the observation equation
//
//     v = f(x^) - l,     its design-matrix row  A = d f / d x  at x^,
//
// with l the observed values of the project, f(x^) the computed ones
// (observed + residual of the model evaluated now), and A from the
// observation model's analytic Jacobian, one column per component of every
// parameter block the observation touches (fixed components included and
// marked: they are not unknowns of the adjustment). SI units: m, rad, and
// A in m/m, m/rad, rad/rad, ... (row unit per column unit).
//
// The external reliability of row k: the effect on every free or weighted
// auxiliary parameter of a bias of the size of the row's MDB in its
// observation, dx = N^-1 A^T P (MDB e_k) (Baarda). It is computed as the
// difference of two Gauss-Newton steps from the adjusted state, with and
// without the bias in the observed value: exact for the linearised model,
// and one factorisation of the normal equations each.
#pragma once

#include "alidade/models/pipeline/adjusted_state.hpp"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace alidade::models {

struct DesignColumn {
  std::string parameter;        // the parameter name (docs/results.md)
  bool fixed = false;           // held at its value: not an unknown
  std::vector<double> per_row;  // d f_row / d parameter, SI
};

struct ObservationLinearisation {
  lsq::ObservationId id = -1;
  ObservationKey key;
  std::vector<std::string> components;           // names of the residual rows
  Eigen::VectorXd observed, computed, residual;  // SI; residual = computed - observed (wrapped)
  std::vector<DesignColumn> columns;
};

struct ParameterEffect {
  std::string parameter;
  double effect = 0;  // SI, change of the estimate
};

// The lsq observation of `key`, if the rebuilt adjustment has one.
std::optional<lsq::ObservationId> find_observation(const RebuiltAdjustment& rebuilt,
                                                   const ObservationKey& key);

// Throws std::runtime_error when the model is undefined at the adjusted state.
ObservationLinearisation linearise_observation(const RebuiltAdjustment& rebuilt,
                                               lsq::ObservationId id);

// The effect on each free or weighted auxiliary parameter of adding `bias_si`
// to the observed value of row `row` of observation `id` (see above).
std::vector<ParameterEffect> bias_effect_on_auxiliary(const Block& block,
                                                      const AdjustedState& state,
                                                      const ObservationKey& key, int row,
                                                      double bias_si);

}  // namespace alidade::models
