// A finished adjustment's state applied to its block again: the lsq problem
// of the project re-built (models/problem_builder.hpp) and set to the
// adjusted values, with the group variance factors, robust weight factors
// and rejections of the final adjustment, so that any observation can be
// re-linearised where the adjustment ended (`alidade explain`).
//
// Parameters are matched by their names (docs/results.md); blocks the result
// does not report (unused drifts) keep their given values. Observations are
// matched by (kind, photo ID, point ID), as result.json lists them.
// Only blocks adjusted in the frame they are given in can be rebuilt: a
// `frame utm model=rigorous` block is adjusted in its Cartesian map frame and
// reported in UTM, so its result does not hold the problem's values
// (InputError).
#pragma once

#include "alidade/models/block.hpp"
#include "alidade/models/problem_builder.hpp"

#include <map>
#include <set>
#include <string>
#include <tuple>

namespace alidade::models {

struct ObservationKey {
  std::string kind, photo, point;  // as in result.json; "" where not applicable
  bool operator<(const ObservationKey& other) const {
    return std::tie(kind, photo, point) < std::tie(other.kind, other.photo, other.point);
  }
  bool operator==(const ObservationKey& other) const = default;
};

struct AdjustedState {
  std::string file;                               // the result it was read from, for messages
  std::map<std::string, double> values;           // parameter name -> value, SI
  std::map<std::string, double> variance_factor;  // group name -> factor in use
  std::map<ObservationKey, double> weight;        // robust weight factor (1 when absent)
  std::set<ObservationKey> rejected;
};

struct RebuiltAdjustment {
  Block block;
  BlockProblem built;
};

// The key of lsq observation `i` of `built`.
ObservationKey observation_key(const Block& block, const BlockProblem& built, lsq::ObservationId i);

// Builds `block`'s problem (approximations first, as the adjustment does)
// and moves it to `state`. Throws InputError for a rigorous UTM block.
RebuiltAdjustment rebuild_adjustment(Block block, const AdjustedState& state);

}  // namespace alidade::models
