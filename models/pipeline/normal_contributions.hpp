// What determines one parameter of a finished adjustment: the contribution
// of each observation to the parameter's diagonal element of the normal
// equations at the adjusted state (models/pipeline/adjusted_state.hpp),
//
//     N_jj = sum_i  a_i,j^T P_i a_i,j  (+ 1 / sigma_prior^2 when weighted),
//
// a_i,j the column of parameter j in observation i's design-matrix block and
// P_i its weight matrix (variance factor and robust weight included). Each
// active observation's share is a_i,j^T P_i a_i,j / N_jj; the shares of all
// observations and the prior add up to 1. N_jj is the information about x_j
// with every other parameter known: the observations with the largest
// shares are those that measure x_j most directly (correlations with other
// parameters can only lower the information of the adjustment, 1 / Q_jj).
#pragma once

#include "alidade/models/pipeline/adjusted_state.hpp"

#include <string>
#include <vector>

namespace alidade::models {

struct NormalContribution {
  ObservationKey observation;  // kind "prior" for a weighted parameter's prior
  double share = 0;            // of N_jj
};

struct NormalDiagonal {
  double total = 0;  // N_jj, 1 / (unit of the parameter)^2
  std::vector<NormalContribution> largest;
};

// The `count` largest contributions to N_jj of parameter `name`, largest
// first; throws InputError when the problem has no such parameter or it is
// fixed.
NormalDiagonal normal_diagonal_contributions(const RebuiltAdjustment& rebuilt,
                                             const std::string& name, const std::string& file,
                                             std::size_t count);

}  // namespace alidade::models
