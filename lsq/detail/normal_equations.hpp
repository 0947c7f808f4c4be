// Assembly of the normal equations, with or without the Schur complement of
// the eliminated (tie-point) blocks.
//
// Whitened residuals e = W r / sqrt(f_g) and Jacobians A = W J / sqrt(f_g)
// (W^T W = Q_ll^-1, f_g the group's variance factor) give, for the reduced
// blocks r and the eliminated blocks p,
//
//     [ B    E ] [dx_r]   [b_r]        B = A_r^T A_r,  E = A_r^T A_p,
//     [ E^T  C ] [dx_p] = [b_p],       C = A_p^T A_p (3x3 per point),  b = -A^T e,
//
// plus priors (1/sigma^2 on the diagonal) and, with damping lambda, lambda
// times the undamped diagonal (floored at 1e-6). Eliminating the points point by point,
//
//     S = B - sum_p E_p C_p^-1 E_p^T,     s = b_r - sum_p E_p C_p^-1 b_p,
//     dx_p = C_p^-1 (b_p - E_p^T dx_r),
//
// S is accumulated into a block-sparse matrix whose pattern is computed
// once, in parallel over chunks of points with one buffer per thread; the
// S positions of every point's block pairs are computed with the pattern.
// Each observation's terms come from its model (ObservationModel::
// add_normal_terms: fixed-size products where the sizes are compile-time
// constants), and the Schur products of a point use fixed sizes for the
// common block sizes; no heap allocation happens per observation or point.
// Fixed components take an identity row and column (their correction is 0).
// Each point's C^-1, b and couplings E from the last assembly are kept for
// the back-substitution (3 n + 12 doubles per point with n its reduced
// unknowns, growing linearly with the observations); the covariance reads
// them too.
#pragma once

#include "alidade/base/huge_pages.hpp"
#include "alidade/lsq/detail/block_sparse_matrix.hpp"
#include "alidade/lsq/normal_terms.hpp"
#include "alidade/lsq/problem.hpp"

#include <Eigen/Core>

#include <atomic>
#include <vector>

namespace alidade::lsq {

class NormalEquations {
 public:
  // eliminate_points: Schur path; otherwise every non-fixed block is reduced.
  NormalEquations(const Problem& problem, bool eliminate_points, int threads);

  const BlockSparseMatrix& reduced_matrix() const { return S_; }
  const Eigen::VectorXd& reduced_rhs() const { return rhs_; }
  int reduced_block_count() const { return static_cast<int>(reduced_blocks_.size()); }
  BlockId reduced_block(int r) const { return reduced_blocks_[r]; }
  int reduced_index(BlockId b) const { return reduced_index_[b]; }  // -1 when not reduced
  // Reduced blocks that should be ordered last (coupled to many others).
  std::vector<bool> global_blocks() const;

  int point_count() const { return static_cast<int>(points_.size()); }
  BlockId point_block(int p) const { return points_[p]; }
  // All observations of eliminated point p, active or not.
  std::span<const ObservationId> point_observations(int p) const {
    return {point_obs_.data() + point_obs_begin_[p],
            static_cast<size_t>(point_obs_begin_[p + 1] - point_obs_begin_[p])};
  }

  // Linearises at the problem's current values. Returns false where a model is undefined.
  bool assemble(const Problem& problem, double lambda);
  // Undamped diagonal of the full normal matrix for every parameter component
  // (laid out like Problem::all_values(); 1 for fixed components), from the last assemble().
  const Eigen::VectorXd& diagonal() const { return diagonal_; }
  // Smallest equilibrated pivot of the point blocks in the last assemble(), and which point.
  const std::vector<int>& undetermined_points() const { return undetermined_points_; }

  // Full correction (laid out like Problem::all_values(), 0 at fixed
  // components) from the reduced solution, by back-substitution of the
  // points with the point systems kept by the last assemble(); `dx_dot_b`,
  // when given, receives dx^T b with b = -A^T e the full right-hand side
  // (for the predicted decrease of v^T P v).
  Eigen::VectorXd back_substitute(const Problem& problem, const Eigen::VectorXd& dx_reduced,
                                  double* dx_dot_b = nullptr) const;
  // The damping weight of a diagonal element: lambda * damping_weight(N_ii) is added.
  static double damping_weight(double diagonal);

  // Eliminated point p's pieces of the last assemble() (with its damping;
  // lambda = 0 for the covariance), read from the caches the
  // back-substitution uses: C_p^-1, and the coupling E_k = A_k^T A_p (size
  // of reduced block k x 3) for each reduced block it touches (its slots, in
  // ascending reduced index).
  const Eigen::Matrix3d& point_C_inverse(int p) const { return point_cache_[p].C_inverse; }
  int point_slot_count(int p) const {
    return static_cast<int>(slot_begin_[p + 1] - slot_begin_[p]);
  }
  int point_slot_reduced(int p, int k) const { return slots_[slot_begin_[p] + k].reduced; }
  Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 3>> point_coupling(int p, int k) const {
    const Slot& slot = slots_[slot_begin_[p] + k];
    return {E_values_.data() + E_begin_[p] + slot.E_offset, S_.block_size(slot.reduced), 3};
  }

  double rank_tolerance = 1e-13;

 private:
  // A reduced block seen by a point, in ascending reduced index.
  struct Slot {
    int reduced;
    int E_offset;  // of its E (n x 3, column-major) within the point's E values
  };
  struct PointCache {
    Eigen::Matrix3d C_inverse;
    Eigen::Vector3d b;
  };
  struct Scratch;
  // The structure, in the constructor's order.
  void classify_blocks(const Problem& problem, bool eliminate_points);
  void group_observations_by_point(const Problem& problem);
  std::vector<std::vector<int>> lay_out_slots(const Problem& problem);
  void locate_in_reduced_matrix(const Problem& problem);
  void locate_point(const Problem& problem, std::int64_t p);
  // One assembly; on one thread without a thread team (small problems solve many).
  bool add_observation_terms(const Problem& problem, double lambda, Eigen::VectorXd& reduced_diag);
  void add_terms_in_parallel(const Problem& problem, double lambda, Eigen::VectorXd& reduced_diag,
                             std::atomic<bool>& ok, std::vector<std::vector<int>>& undetermined);
  bool add_point_terms(const Problem& problem, int p, double lambda, Scratch& s,
                       std::vector<int>& undetermined);
  void add_reduced_diagonal_terms(const Problem& problem, double lambda,
                                  Eigen::VectorXd& reduced_diag);
  void fill_targets(const Problem& problem, ObservationId i, Scratch& s) const;
  bool linearize_direct(const Problem& problem, ObservationId i, Scratch& s) const;
  bool linearize_point(const Problem& problem, int p, double lambda, Scratch& s, double* E,
                       PointCache& cache, Eigen::Vector3d& undamped_diagonal,
                       double& min_pivot) const;
  void subtract_schur(int p, const double* E, const PointCache& cache, Scratch& s) const;
  double substitute_point(const Problem& problem, int p, const Eigen::VectorXd& dx_reduced,
                          Eigen::VectorXd& dx) const;

  int threads_;
  std::vector<BlockId> reduced_blocks_;
  base::LargeVector<int> reduced_index_;
  base::LargeVector<BlockId> points_;
  base::LargeVector<int> point_index_;               // block -> point index or -1
  base::LargeVector<std::int64_t> point_obs_begin_;  // CSR: observations of each point
  base::LargeVector<ObservationId> point_obs_;
  std::vector<ObservationId> direct_obs_;       // observations touching no eliminated block
  std::vector<std::uint8_t> fixed_;             // per parameter component: 1 when fixed
  std::vector<std::uint8_t> block_has_fixed_;   // per block
  base::LargeVector<std::int64_t> slot_begin_;  // CSR per point into slots_
  base::LargeVector<Slot> slots_;
  base::LargeVector<std::int64_t>
      pair_begin_;                      // CSR per point: S offsets of its slot pairs (a <= c),
  base::LargeVector<int> pair_offset_;  //   in the order c (c + 1) / 2 + a
  base::LargeVector<int> obs_slot_;     // per observation block (flat like the problem's): slot
  base::LargeVector<std::int64_t> E_begin_;    // CSR per point into E_values_
  base::LargeVector<double> E_values_;         // from the last assemble()
  base::LargeVector<PointCache> point_cache_;  // from the last assemble()
  BlockSparseMatrix S_;
  Eigen::VectorXd rhs_;
  Eigen::VectorXd diagonal_;
  std::vector<int> undetermined_points_;
  std::vector<base::LargeVector<double>> S_buffers_, rhs_buffers_, diag_buffers_;  // threads 1..
};

}  // namespace alidade::lsq
