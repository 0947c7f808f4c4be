// A block of S^-1 at a few scalar indices, from the supernodal Cholesky
// factor S(p, p) = L L^T (CHOLMOD's layout, selected_inverse.hpp), by
// triangular solves restricted to the part of the elimination tree above
// those indices.
//
// With k the factor position of index j (p[k] = j), column j of S^-1 is
// P^T L^-T L^-1 e_k. y = L^-1 e_k is zero outside the ancestors of k's
// supernode in the supernodal elimination tree (the parent of supernode s
// is the supernode of the first row below s's own columns), and x = L^-T y
// at a supernode depends only on y there and on x at its ancestors. So for
// a set of indices both solves run over T, the union of the paths from
// their supernodes to the root, and give x exactly on T; the rows R below a
// supernode of T are columns of its ancestors, so they lie in T too. All
// the right-hand sides go together, as one dense block per supernode
// (BLAS 3): forward, the supernodes of T in ascending order (children
// before parents),
//     Y_J <- L_JJ^-1 Y_J,    Y_R <- Y_R - L_RJ Y_J,
// then backward, in descending order,
//     X_J <- L_JJ^-T (Y_J - L_RJ^T X_R).
// The cost is that of the factor's part on T (the root's separators and the
// block-global parameters for the indices of an aerial block's auxiliary
// parameters) for each right-hand side, instead of the whole factor's.
//
// The right-hand sides are taken kInverseBlockColumns at a time, those
// groups shared out to `threads` threads, each group solved on one thread
// with single-threaded BLAS: the groups, and so the values, are the same
// on any thread count.
#pragma once

#include "alidade/lsq/detail/selected_inverse.hpp"

#include <Eigen/Core>

#include <vector>

namespace alidade::lsq {

inline constexpr int kInverseBlockColumns = 16;

// (S^-1)(indices[a], indices[b]) for all a, b; `factor_position[j]` is the
// factor position of original index j (the inverse of the permutation).
Eigen::MatrixXd inverse_block(const SupernodalFactor& factor,
                              const std::vector<int>& factor_position,
                              const std::vector<int>& indices, int threads);

}  // namespace alidade::lsq
