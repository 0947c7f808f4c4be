// Names of the parameter states (see parameter_state.hpp).
#include "alidade/models/pipeline/parameter_state.hpp"

#include "alidade/models/observations/calibration_prior.hpp"

namespace alidade::models {

const char* parameter_state_name(ParameterState state) {
  switch (state) {
    case ParameterState::free:
      return "free";
    case ParameterState::fixed:
      return "fixed";
    case ParameterState::weighted:
      return "weighted";
  }
  return "free";
}

std::optional<ParameterState> parameter_state_from_name(std::string_view name) {
  for (const ParameterState state :
       {ParameterState::free, ParameterState::fixed, ParameterState::weighted})
    if (name == parameter_state_name(state)) return state;
  return std::nullopt;
}

ReportedState reported_state(const lsq::Problem& problem, const Block& block, lsq::BlockId b, int c,
                             bool auxiliary) {
  if (auxiliary)
    if (const auto carried = calibration_prior_sigma(block, problem.component_name(b, c)))
      return {ParameterState::weighted, *carried};
  switch (problem.state(b, c)) {
    case lsq::ComponentState::free:
      return {ParameterState::free, 0};
    case lsq::ComponentState::weighted:
      return {ParameterState::weighted, problem.prior_sigma(b, c)};
    case lsq::ComponentState::fixed:
      break;
  }
  return {ParameterState::fixed, 0};
}

}  // namespace alidade::models
