// The text `alidade explain` prints (docs/command-line.md): one observation
// of a finished adjustment with its equation's numbers, or one parameter
// with what determines it. Every number is in SI units (m, rad, s and their
// ratios), as in result.json; the statistics are result.json's own values,
// the design-matrix row and the computed value those of the observation
// model re-linearised at the adjusted parameters.
#pragma once

#include "alidade/io/report/stored_explanation.hpp"
#include "alidade/models/pipeline/normal_contributions.hpp"
#include "alidade/models/pipeline/observation_linearisation.hpp"

#include <string>
#include <vector>

namespace alidade::io {

struct Correlation {
  std::string parameter;
  double rho = 0;
};

// The observation: its equation, observed, computed, residual, sigma,
// weight, redundancy number, w-test and MDB per row, its design-matrix row
// with the parameters' adjusted values, and per row the effect of a bias of
// one MDB on the free auxiliary parameters (effects[row], the same
// parameters in the same order for every row).
std::string observation_explanation_text(
    const models::ObservationLinearisation& linearisation, const StoredObservation& stored,
    const StoredExplanationInput& input,
    const std::vector<std::vector<models::ParameterEffect>>& effects);

// The parameter: estimate, sigma, the largest contributions to its
// normal-equation diagonal, its strongest correlations.
std::string parameter_explanation_text(const std::string& name, const StoredParameter& parameter,
                                       const models::NormalDiagonal& diagonal,
                                       const std::vector<Correlation>& correlations);

// The strongest correlations of auxiliary parameter `name` with the other
// auxiliary parameters, from result.json's auxiliary cofactors, largest
// |rho| first; empty for a photo or point parameter (result.json keeps no
// cofactors of them).
std::vector<Correlation> strongest_correlations(const StoredResult& cofactors,
                                                const std::string& name, std::size_t count);

}  // namespace alidade::io
