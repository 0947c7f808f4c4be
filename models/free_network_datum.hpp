// What the problem builder decided for a free network (`datum free`,
// docs/adjustment.md "Free networks"): the datum directions, the points
// whose coordinates carry the inner constraints, and the minimal datum the
// problem is adjusted in before the result is expressed in the datum of the
// inner constraints (models/free_network.hpp).
#pragma once

#include "alidade/lsq/problem.hpp"

#include <utility>
#include <vector>

namespace alidade::models {

struct FreeNetworkDatum {
  int directions = 0;                              // 0: not a free network; else 7
  std::vector<lsq::BlockId> points;                // the chosen points' blocks
  std::vector<std::pair<lsq::BlockId, int>> held;  // the minimal datum: photo A, one of B
  bool all_points = true;                          // points=all
};

}  // namespace alidade::models
