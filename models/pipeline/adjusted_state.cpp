// Re-building an adjusted problem at its final state (see adjusted_state.hpp).
#include "alidade/models/pipeline/adjusted_state.hpp"

#include "alidade/models/input_error.hpp"
#include "alidade/models/photogrammetry/approximations.hpp"
#include "alidade/models/pipeline/result_assembly.hpp"

#include <utility>

namespace alidade::models {
namespace {

void set_values(lsq::Problem& problem, const AdjustedState& state) {
  for (lsq::BlockId b = 0; b < problem.block_count(); ++b) {
    const auto values = problem.values(b);
    for (int c = 0; c < problem.block_size(b); ++c) {
      const auto it = state.values.find(problem.component_name(b, c));
      if (it != state.values.end()) values[c] = it->second;
    }
  }
}

void set_factors(lsq::Problem& problem, const AdjustedState& state) {
  for (lsq::GroupId g = 0; g < problem.group_count(); ++g) {
    const auto it = state.variance_factor.find(problem.group_name(g));
    if (it != state.variance_factor.end()) problem.set_variance_factor(g, it->second);
  }
}

void set_weights(const Block& block, BlockProblem& built, const AdjustedState& state) {
  lsq::Problem& problem = built.problem;
  for (lsq::ObservationId i = 0; i < problem.observation_count(); ++i) {
    const ObservationKey key = observation_key(block, built, i);
    if (state.rejected.count(key)) problem.set_active(i, false);
    const auto it = state.weight.find(key);
    if (it != state.weight.end() && it->second != 1.0) problem.set_weight_factor(i, it->second);
  }
}

}  // namespace

ObservationKey observation_key(const Block& block, const BlockProblem& built,
                               lsq::ObservationId i) {
  const ObservationSource& source = built.source[i];
  ObservationKey key{observation_kind_name(source.kind), {}, {}};
  describe_source(block, source, key.photo, key.point);
  return key;
}

RebuiltAdjustment rebuild_adjustment(Block block, const AdjustedState& state) {
  if (block.frame.kind == FrameKind::utm && block.frame.utm_model == UtmModel::rigorous)
    throw InputError({state.file, 0},
                     "the project is a rigorous UTM block (adjusted in its Cartesian map frame, "
                     "reported in UTM): its observations cannot be re-linearised from the "
                     "reported values; use frame utm model=plane, local or geocentric");
  compute_approximations(block);
  RebuiltAdjustment rebuilt{std::move(block), {}};
  rebuilt.built = build_problem(rebuilt.block);
  set_values(rebuilt.built.problem, state);
  set_factors(rebuilt.built.problem, state);
  set_weights(rebuilt.block, rebuilt.built, state);
  return rebuilt;
}

}  // namespace alidade::models
