// Cofactors of a free network in the datum of inner constraints, by the
// S-transformation of the cofactors of a minimal datum.
//
// A free network's normal matrix N (n x n) is singular with a known null
// space: N G = 0 for the d columns of G (n x d, the datum directions, e.g.
// the 3 translations, 3 rotations and the scale of a photogrammetric block).
// The problem is adjusted in a minimal datum (d components held fixed); its
// cofactors Q (zero rows and columns at the held components) are a
// generalised inverse of N. The datum of inner constraints over a chosen set
// of components (W the 0/1 diagonal matrix that selects them) is
//     G^T W dx = 0,
// and its cofactors are the S-transformation of Q,
//     Q_W = S Q S^T,   S = I - G (G^T W G)^-1 G^T W,
// the generalised inverse of N that satisfies the constraints and has the
// smallest trace over the chosen components (with W = I the pseudo-inverse).
// With Y = Q W G (n x d), K = (G^T W G)^-1 Y^T (d x n) and M = K W G (G^T W G)^-T,
//     Q_W(a, b) = Q(a, b) - G_a K_b - K_a^T G_b^T + G_a M G_b^T
// for the blocks a, b (G_a the rows of G of block a, K_b the columns of K).
// Y takes d solves with the factor of the minimal datum's normal equations
// (on the Schur path: the reduced solve, then each point's back-substitution)
// and is kept with G and K: 3 n d doubles, linear in the problem; no matrix
// of the problem's size is formed. Q(a, b) comes from lsq::Covariance, so
// Q_W(a, b) is available for the pairs of blocks Covariance holds.
#pragma once

#include "alidade/lsq/covariance.hpp"
#include "alidade/lsq/problem.hpp"
#include "alidade/lsq/solver.hpp"

#include <Eigen/Core>

#include <vector>

namespace alidade::lsq {

class InnerConstraintCofactors {
 public:
  // `problem` at the estimates in its minimal datum; `null_space` laid out
  // like Problem::all_values() (n x d); `chosen` per parameter component.
  // Throws CofactorsUnavailable when the normal equations are singular or
  // G^T W G is (the chosen components do not define the d directions).
  InnerConstraintCofactors(const Problem& problem, const SolverOptions& options,
                           Eigen::MatrixXd null_space, const std::vector<bool>& chosen);

  // Q_W(a, b), size(a) x size(b); throws std::out_of_range where Covariance
  // does not hold Q(a, b).
  Eigen::MatrixXd cofactor(BlockId a, BlockId b) const;

 private:
  const Problem& problem_;
  Covariance minimal_;
  Eigen::MatrixXd G_;  // n x d
  Eigen::MatrixXd K_;  // d x n
  Eigen::MatrixXd M_;  // d x d
};

}  // namespace alidade::lsq
