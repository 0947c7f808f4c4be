// Cofactors of the estimated parameters, Q_xx = N^-1 (in units of the a
// priori variance; multiply by sigma0^2 for covariances).
//
// The full inverse is never formed. For the reduced system S the entries of
// S^-1 on the pattern of its Cholesky factor follow from the Takahashi
// recurrences; for an eliminated (point) block p with its 3x3 normal block C
// and coupling E to the reduced blocks,
//     Q_pp = C^-1 + C^-1 E^T Q_cc E C^-1,     Q_pc = -C^-1 E^T Q_cc.
// That yields the cofactor block of every pair of blocks that share an
// observation, which is what reliability analysis needs. For the few blocks
// that Problem::has_joint_cofactors marks (block-global parameters) the
// full cofactor matrix among them is kept as well: the columns of S^-1 for
// their components, one solve S x = e_j with the factor each, so that
// joint tests may take any set of them. Cost: about one factorisation for
// the selected inverse (supernodal, selected_inverse.hpp), one assembly for
// the point blocks, one solve per marked component.
#pragma once

#include "alidade/lsq/problem.hpp"
#include "alidade/lsq/solver.hpp"

#include <Eigen/Core>

#include <memory>
#include <stdexcept>

namespace alidade::lsq {

// Cofactors that do not exist or are not held: the normal equations are
// singular (or a model undefined) at the estimates, or a computation needs
// the cofactor block of a pair of blocks that Covariance does not hold.
class CofactorsUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Covariance {
 public:
  // Factors the normal equations of `problem` at its current state (the
  // estimates) with the given linear-solver path and computes the selected
  // inverse. Throws CofactorsUnavailable when the system is singular.
  Covariance(const Problem& problem, const SolverOptions& options);
  ~Covariance();
  Covariance(Covariance&&) noexcept;
  Covariance& operator=(Covariance&&) noexcept;

  // Cofactor block Q(a, b), size(a) x size(b). Available for a == b, for
  // any two blocks that share an observation (or are coupled through a
  // point) and for any two marked blocks (Problem::has_joint_cofactors); throws std::out_of_range
  // for others. Fixed blocks and fixed components have zero cofactors.
  Eigen::MatrixXd cofactor(BlockId a, BlockId b) const;
  // The same into `Q` (resized), which reuses Q's storage when the size is unchanged.
  void cofactor(BlockId a, BlockId b, Eigen::MatrixXd& Q) const;
  // Whether cofactor(a, b) is available.
  bool has_cofactor(BlockId a, BlockId b) const;

  // Q(a, b) without a copy where it is stored as a dense block: `data`
  // column-major with leading dimension `stride`, holding Q(a, b) itself or,
  // with `transposed`, Q(b, a). Rows and columns of fixed components are NOT
  // zeroed (callers zero their Jacobian columns instead). data == nullptr
  // when the pair is not stored densely (or involves a fixed block): use
  // cofactor() then.
  struct StoredBlock {
    const double* data = nullptr;
    int stride = 0;
    bool transposed = false;
  };
  StoredBlock stored_cofactor(BlockId a, BlockId b) const;

  struct Impl;  // defined in covariance.cpp

 private:
  friend class Adjustment;  // computes the cofactors from its own structure
  explicit Covariance(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace alidade::lsq
