// Detection of the (near) null space of the normal matrix S.
//
// Cholesky pivots alone do not reveal rank reliably: rounding in the
// elimination can leave a true null direction with an equilibrated pivot of
// 1e-7 while a weak but determined direction has 1e-5. So the pivots only
// nominate candidates; the decision is made on the generalised eigenvalues
// rho of (S, D), D = diag(S), in the subspace spanned by the candidates'
// null vectors and a few random vectors, refined by inverse (subspace)
// iteration with the factor at hand (F ~ S, perhaps with a tiny shift):
//     X <- F^-1 D X,  D-orthonormalise;  then Rayleigh-Ritz on X^T S X, X^T D X.
// Directions with rho below the tolerance are the undetermined ones.
#pragma once

#include "alidade/lsq/detail/block_sparse_matrix.hpp"
#include "alidade/lsq/detail/linear_solver.hpp"

#include <Eigen/Core>

#include <vector>

namespace alidade::lsq {

// Null-space basis of S (columns, original scalar order); empty when S is of
// full rank. `solver` holds a factorisation of S or of S plus a tiny shift.
std::vector<Eigen::VectorXd> null_space(const BlockSparseMatrix& S, const LinearSolver& solver,
                                        double rank_tolerance);

}  // namespace alidade::lsq
