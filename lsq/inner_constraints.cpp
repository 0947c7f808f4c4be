// The S-transformation to the datum of inner constraints; see inner_constraints.hpp.
#include "alidade/lsq/inner_constraints.hpp"

#include "alidade/lsq/detail/linearized_system.hpp"

#include <Eigen/LU>

namespace alidade::lsq {
namespace {

// x = N^-1 g for the full normal matrix of the minimal datum (laid out like
// Problem::all_values(), zero at fixed components), from the Schur complement
//     S x_r = g_r - sum_p E_p C_p^-1 g_p,   x_p = C_p^-1 (g_p - E_p^T x_r).
Eigen::VectorXd solve_full(const Problem& problem, const LinearizedSystem& system,
                           Eigen::VectorXd g) {
  for (BlockId b = 0; b < problem.block_count(); ++b)
    for (int c = 0; c < problem.block_size(b); ++c)
      if (problem.state(b, c) == ComponentState::fixed) g[problem.offset(b) + c] = 0.0;
  const NormalEquations& ne = system.equations;
  const BlockSparseMatrix& S = ne.reduced_matrix();
  Eigen::VectorXd reduced(S.scalar_size());
  for (int r = 0; r < ne.reduced_block_count(); ++r) {
    const BlockId b = ne.reduced_block(r);
    reduced.segment(S.block_start(r), problem.block_size(b)) =
        g.segment(problem.offset(b), problem.block_size(b));
  }
  for (int p = 0; p < ne.point_count(); ++p) {
    const Eigen::Vector3d c_inv_g =
        ne.point_C_inverse(p) * g.segment<3>(problem.offset(ne.point_block(p)));
    for (int k = 0; k < ne.point_slot_count(p); ++k) {
      const int r = ne.point_slot_reduced(p, k);
      reduced.segment(S.block_start(r), S.block_size(r)) -= ne.point_coupling(p, k) * c_inv_g;
    }
  }
  system.solver->solve(reduced);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(g.size());
  for (int r = 0; r < ne.reduced_block_count(); ++r) {
    const BlockId b = ne.reduced_block(r);
    x.segment(problem.offset(b), problem.block_size(b)) =
        reduced.segment(S.block_start(r), problem.block_size(b));
  }
  for (int p = 0; p < ne.point_count(); ++p) {
    const auto offset = problem.offset(ne.point_block(p));
    Eigen::Vector3d rhs = g.segment<3>(offset);
    for (int k = 0; k < ne.point_slot_count(p); ++k) {
      const int r = ne.point_slot_reduced(p, k);
      rhs -=
          ne.point_coupling(p, k).transpose() * reduced.segment(S.block_start(r), S.block_size(r));
    }
    x.segment<3>(offset) = ne.point_C_inverse(p) * rhs;
  }
  for (BlockId b = 0; b < problem.block_count(); ++b)
    for (int c = 0; c < problem.block_size(b); ++c)
      if (problem.state(b, c) == ComponentState::fixed) x[problem.offset(b) + c] = 0.0;
  return x;
}

// Y = Q W G, one solve per datum direction.
Eigen::MatrixXd cofactors_times_directions(const Problem& problem, const SolverOptions& options,
                                           const Eigen::MatrixXd& WG) {
  auto system = make_linearized_system(problem, options);
  if (!system->equations.assemble(problem, 0.0))
    throw CofactorsUnavailable("an observation model is undefined at the estimates");
  if (!system->solver->factorize(system->equations.reduced_matrix()))
    throw CofactorsUnavailable("the normal equations of the minimal datum are singular");
  Eigen::MatrixXd Y(WG.rows(), WG.cols());
  for (Eigen::Index d = 0; d < WG.cols(); ++d) Y.col(d) = solve_full(problem, *system, WG.col(d));
  return Y;
}

}  // namespace

InnerConstraintCofactors::InnerConstraintCofactors(const Problem& problem,
                                                   const SolverOptions& options,
                                                   Eigen::MatrixXd null_space,
                                                   const std::vector<bool>& chosen)
    : problem_(problem), minimal_(problem, options), G_(std::move(null_space)) {
  Eigen::MatrixXd WG = G_;
  for (Eigen::Index i = 0; i < WG.rows(); ++i)
    if (!chosen[static_cast<std::size_t>(i)]) WG.row(i).setZero();
  const Eigen::MatrixXd GtWG = G_.transpose() * WG;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(GtWG);
  if (!lu.isInvertible())
    throw CofactorsUnavailable(
        "the chosen components do not define the datum directions (G^T W G is singular)");
  const Eigen::MatrixXd Y = cofactors_times_directions(problem, options, WG);
  K_ = lu.solve(Y.transpose());
  M_ = lu.solve((K_ * WG).transpose()).transpose();
}

Eigen::MatrixXd InnerConstraintCofactors::cofactor(BlockId a, BlockId b) const {
  const auto oa = problem_.offset(a), ob = problem_.offset(b);
  const int na = problem_.block_size(a), nb = problem_.block_size(b);
  const auto Ga = G_.middleRows(oa, na);
  const auto Gb = G_.middleRows(ob, nb);
  const auto Ka = K_.middleCols(oa, na);
  const auto Kb = K_.middleCols(ob, nb);
  return minimal_.cofactor(a, b) - Ga * Kb - Ka.transpose() * Gb.transpose() +
         Ga * M_ * Gb.transpose();
}

}  // namespace alidade::lsq
