// Factorisation of the symmetric positive (semi-)definite normal matrix S.
//
// The pattern is fixed when the solver is made (one symbolic analysis per
// adjustment); factorize() may then be called for new values as often as
// needed. After a successful factorisation the solver reports the
// equilibrated pivots  d_j / S_jj  (d_j the j-th pivot of S = L D L^T in
// factor order): a pivot far below 1 means column j is almost a linear
// combination of the columns eliminated before it. For such a column,
// x = P^T L^-T e_j spans the (near) null space: S x = P^T L D e_j ~ 0.
#pragma once

#include "alidade/lsq/detail/block_sparse_matrix.hpp"
#include "alidade/lsq/solver.hpp"

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace alidade::lsq {

// Entries of S^-1 on (at least) the pattern of S, in original scalar indices.
class SelectedInverse {
 public:
  virtual ~SelectedInverse() = default;
  // (S^-1)_ij; throws std::out_of_range when (i, j) is outside the computed subset.
  virtual double operator()(int i, int j) const = 0;
  virtual bool contains(int i, int j) const = 0;
};

class LinearSolver {
 public:
  virtual ~LinearSolver() = default;

  // Factors S (values in the pattern it was made for). Returns false when S
  // is not numerically positive definite; the factor is then not to be used.
  virtual bool factorize(const BlockSparseMatrix& S) = 0;
  // Overwrites b with S^-1 b.
  virtual void solve(Eigen::VectorXd& b) const = 0;
  // Equilibrated pivot of each column in factor order, and the scalar index
  // (original order) of each factor column.
  virtual std::vector<double> equilibrated_pivots(const BlockSparseMatrix& S) const = 0;
  virtual std::vector<int> factor_order() const = 0;
  // x = P^T L^-T e_j for factor column j (original order).
  virtual Eigen::VectorXd null_vector(int factor_column) const = 0;
  // S^-1 on the pattern of the factor (sparse) or whole (dense).
  virtual std::unique_ptr<SelectedInverse> selected_inverse() const = 0;
  // The block (S^-1)(indices, indices) (original scalar indices), also
  // where it lies outside the factor's pattern (inverse_block.hpp).
  virtual Eigen::MatrixXd inverse_block(const std::vector<int>& indices) const = 0;
  // The fill-reducing ordering in use and the size of the factor, in words.
  virtual std::string ordering_description() const = 0;
};

// Supernodal Cholesky on CHOLMOD's symbolic analysis. The fill-reducing
// ordering is computed on the block graph, by constrained minimum degree
// (CAMD) or nested dissection (METIS), whichever needs fewer flops
// (block_ordering.hpp): blocks with `order_last` set (block-global
// parameters coupled to much of the system) are ordered after all others;
// the block order is expanded to scalars and given to CHOLMOD. The numeric
// factorisation and the triangular solves are those `factorization` names
// (solver.hpp): the tree-parallel ones of supernodal_numeric.hpp on
// `threads` threads, or CHOLMOD's own with `threads` BLAS threads.
std::unique_ptr<LinearSolver> make_cholmod_solver(const BlockSparseMatrix& pattern,
                                                  const std::vector<bool>& order_last, int threads,
                                                  Factorization factorization);

// Dense Cholesky (Eigen) of the same matrix, for small systems.
std::unique_ptr<LinearSolver> make_dense_solver(const BlockSparseMatrix& pattern);

}  // namespace alidade::lsq
