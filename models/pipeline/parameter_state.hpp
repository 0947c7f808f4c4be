// A parameter's state in the adjustment, as the results report it: free,
// held at its given value (fixed), or weighted by an a priori sigma
// (`estimate ... sigma.NAME=`, or the covariance of `calibration FILE
// weighted`, which is an observation in lsq but a prior on the parameter).
#pragma once

#include "alidade/lsq/problem.hpp"

#include <optional>
#include <string_view>

namespace alidade::models {

struct Block;

enum class ParameterState { free, fixed, weighted };

// "free", "fixed" or "weighted" (result.json, report.txt).
const char* parameter_state_name(ParameterState state);
// The state named so; nullopt for any other text.
std::optional<ParameterState> parameter_state_from_name(std::string_view name);

// How component `c` of block `b` of a built block is reported: its lsq
// state, weighted with the carried sigma where the calibration prior
// (models/observations/calibration_prior.hpp) weights an auxiliary
// parameter, and the a priori sigma of a weighted one (0 otherwise).
struct ReportedState {
  ParameterState state = ParameterState::free;
  double prior_sigma = 0;
};
ReportedState reported_state(const lsq::Problem& problem, const Block& block, lsq::BlockId b, int c,
                             bool auxiliary);

}  // namespace alidade::models
