// Path selection and construction of the normal-equation structure.
#include "alidade/lsq/detail/linearized_system.hpp"

#include <omp.h>

namespace alidade::lsq {

std::unique_ptr<LinearizedSystem> make_linearized_system(const Problem& problem,
                                                         const SolverOptions& options) {
  LinearSolverType path = options.linear_solver;
  if (path == LinearSolverType::automatic) {
    bool any_eliminated = false;
    for (BlockId b = 0; b < problem.block_count() && !any_eliminated; ++b)
      any_eliminated = problem.is_eliminated(b) && !problem.is_block_fixed(b);
    if (any_eliminated)
      path = LinearSolverType::sparse_schur;
    else if (problem.unknown_count() <= options.dense_unknown_limit)
      path = LinearSolverType::dense;
    else
      path = LinearSolverType::sparse_plain;
  }
  const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
  auto system = std::unique_ptr<LinearizedSystem>(new LinearizedSystem{
      path, NormalEquations(problem, path == LinearSolverType::sparse_schur, threads), nullptr});
  system->equations.rank_tolerance = options.rank_tolerance;
  const BlockSparseMatrix& S = system->equations.reduced_matrix();
  if (path == LinearSolverType::dense || S.scalar_size() == 0)
    system->solver = make_dense_solver(S);
  else
    system->solver =
        make_cholmod_solver(S, system->equations.global_blocks(), threads, options.factorization);
  return system;
}

}  // namespace alidade::lsq
