// One observation re-linearised at the adjusted state (see observation_linearisation.hpp).
#include "alidade/models/pipeline/observation_linearisation.hpp"

#include "alidade/lsq/adjustment.hpp"
#include "alidade/models/input_error.hpp"
#include "alidade/models/observations/observation_kind.hpp"

#include <stdexcept>
#include <utility>

namespace alidade::models {
namespace {

// The observed values of the residual rows of `source`, as the project gives them, SI.
Eigen::VectorXd observed_values(const Block& block, const ObservationSource& source) {
  const ObservationKindInfo& kind = describe(source.kind);
  const std::vector<int> rows = kind.observed(block, source.index);
  Eigen::VectorXd observed(static_cast<Eigen::Index>(rows.size()));
  for (std::size_t r = 0; r < rows.size(); ++r)
    observed(static_cast<Eigen::Index>(r)) = kind.observed_value(block, source.index, rows[r]);
  return observed;
}

// lsq's Jacobians are row-major, residual rows by block components.
using RowMajorJacobian = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

std::vector<DesignColumn> design_columns(const BlockProblem& built, lsq::ObservationId id,
                                         const std::vector<RowMajorJacobian>& jacobians) {
  const lsq::Problem& problem = built.problem;
  std::vector<DesignColumn> columns;
  const auto blocks = problem.observation_blocks(id);
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    if (!built.reported[blocks[k]]) continue;  // a block the project does not use, fixed at 0
    for (int c = 0; c < problem.block_size(blocks[k]); ++c) {
      DesignColumn column{problem.component_name(blocks[k], c),
                          problem.state(blocks[k], c) == lsq::ComponentState::fixed,
                          {}};
      for (Eigen::Index r = 0; r < jacobians[k].rows(); ++r)
        column.per_row.push_back(jacobians[k](r, c));
      columns.push_back(std::move(column));
    }
  }
  return columns;
}

// Every parameter value after one undamped Gauss-Newton step from the state.
Eigen::VectorXd stepped_values(RebuiltAdjustment& rebuilt) {
  lsq::SolverOptions options;
  options.max_iterations = 1;
  options.levenberg_marquardt = false;
  lsq::Adjustment adjustment(rebuilt.built.problem, options);
  adjustment.solve();
  return rebuilt.built.problem.all_values();
}

}  // namespace

std::optional<lsq::ObservationId> find_observation(const RebuiltAdjustment& rebuilt,
                                                   const ObservationKey& key) {
  const lsq::Problem& problem = rebuilt.built.problem;
  for (lsq::ObservationId i = 0; i < problem.observation_count(); ++i)
    if (observation_key(rebuilt.block, rebuilt.built, i) == key) return i;
  return std::nullopt;
}

ObservationLinearisation linearise_observation(const RebuiltAdjustment& rebuilt,
                                               lsq::ObservationId id) {
  const lsq::Problem& problem = rebuilt.built.problem;
  const int m = problem.residual_size(id);
  std::vector<RowMajorJacobian> jacobians;
  for (const lsq::BlockId b : problem.observation_blocks(id))
    jacobians.emplace_back(m, problem.block_size(b));
  std::vector<double*> pointers;
  for (RowMajorJacobian& jacobian : jacobians) pointers.push_back(jacobian.data());
  Eigen::VectorXd residual(m);
  if (!problem.evaluate(id, residual.data(), pointers.data()))
    throw std::runtime_error("the observation model is undefined at the adjusted state");

  ObservationLinearisation out;
  out.id = id;
  out.key = observation_key(rebuilt.block, rebuilt.built, id);
  const ObservationSource& source = rebuilt.built.source[id];
  const ObservationKindInfo& kind = describe(source.kind);
  for (const int c : kind.observed(rebuilt.block, source.index))
    out.components.emplace_back(kind.component_name(rebuilt.block, c));
  out.observed = observed_values(rebuilt.block, source);
  out.residual = residual;
  out.computed = out.observed + residual;
  out.columns = design_columns(rebuilt.built, id, jacobians);
  return out;
}

std::vector<ParameterEffect> bias_effect_on_auxiliary(const Block& block,
                                                      const AdjustedState& state,
                                                      const ObservationKey& key, int row,
                                                      double bias_si) {
  RebuiltAdjustment plain = rebuild_adjustment(block, state);
  const auto id = find_observation(plain, key);
  if (!id) throw InputError({state.file, 0}, "no such observation in the project", key.kind);
  const ObservationSource source = plain.built.source[*id];
  const ObservationKindInfo& kind = describe(source.kind);
  const int component = kind.observed(plain.block, source.index).at(static_cast<std::size_t>(row));
  Block biased = block;
  kind.set_observed_value(biased, source.index, component,
                          kind.observed_value(biased, source.index, component) + bias_si);
  RebuiltAdjustment shifted = rebuild_adjustment(std::move(biased), state);
  const Eigen::VectorXd difference = stepped_values(shifted) - stepped_values(plain);

  std::vector<ParameterEffect> effects;
  const lsq::Problem& problem = plain.built.problem;
  std::vector<bool> photo_or_point(problem.block_count(), false);
  for (const lsq::BlockId b : plain.built.photo)
    if (b >= 0) photo_or_point[b] = true;
  for (const lsq::BlockId b : plain.built.point)
    if (b >= 0) photo_or_point[b] = true;
  for (lsq::BlockId b = 0; b < problem.block_count(); ++b) {
    if (photo_or_point[b] || !plain.built.reported[b]) continue;
    for (int c = 0; c < problem.block_size(b); ++c)
      if (problem.state(b, c) != lsq::ComponentState::fixed)
        effects.push_back({problem.component_name(b, c), difference(problem.offset(b) + c)});
  }
  return effects;
}

}  // namespace alidade::models
