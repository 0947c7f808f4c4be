// Numeric supernodal Cholesky factorisation  S(p, p) = L L^T  on the
// symbolic factor of CHOLMOD's analysis (cholmod_solver.cpp), the
// independent subtrees of the elimination tree factored in parallel.
//
// Left-looking, as CHOLMOD's own numeric factorisation. Supernode s, with
// columns J and the rows R below them, is formed from the columns J of
// S(p, p) and the updates of its descendants d (the supernodes whose rows
// meet J):
//     [L_JJ; L_RJ]  <-  [S_JJ; S_RJ] - sum_d [L_Jd; L_Rd] L_Jd^T,
// then L_JJ <- chol(L_JJ) and L_RJ <- L_RJ L_JJ^-T. A supernode reads only
// its descendants, so disjoint subtrees factor independently.
//
// The tree is cut once, when the pattern is known (Geist and Ng): the
// heaviest subtree of the cut is replaced by its children until the
// subtrees, dealt to the threads by decreasing flops, load every thread
// within 5 % of an even share. Each thread factors its subtrees in postorder
// with single-threaded BLAS. The supernodes above the cut follow one at a
// time: for a heavy one every thread sums a fixed share of its descendant
// updates into a buffer of its own, the buffers are added in thread order,
// the diagonal block of a large one (256 columns or more: the root, which
// holds the top separator and the block-global parameters) is factored by
// the team panel by panel (right-looking, 128 columns a panel), and the rows
// below the diagonal block are solved in shares. The factor therefore
// depends on the thread count in rounding only, never on timing.
#pragma once

#include "alidade/base/huge_pages.hpp"
#include "alidade/lsq/detail/block_sparse_matrix.hpp"

#include <cholmod.h>

#include <atomic>
#include <vector>

namespace alidade::lsq {

class SupernodalNumeric {
 public:
  // `symbolic`: a supernodal factor from cholmod_analyze_p (its Perm and
  // supernode arrays are read here and copied); `S`: the matrix whose
  // pattern was analysed (upper triangle, see block_sparse_matrix.hpp).
  SupernodalNumeric(const cholmod_factor& symbolic, const BlockSparseMatrix& S, int threads);

  // Writes the values of L into `factor_values` (CHOLMOD's supernodal
  // layout for the analysed factor). Returns false when S is not
  // numerically positive definite; the values are then incomplete.
  bool factorize(const BlockSparseMatrix& S, double* factor_values);

  // Overwrites b (original order, n entries) with S^-1 b from the factor
  // `factor_values` written by factorize(): y = L^-1 P b, then
  // x = P^T L^-T y. The forward solve runs up the tree (a supernode reads
  // its descendants' y through the updates above), the backward solve down
  // it (a supernode reads its ancestors' x), each thread on its subtrees of
  // the cut and the supernodes above the cut on one thread.
  void solve(const double* factor_values, const int* permutation, double* b) const;

  int threads() const { return threads_; }
  // Flops of the supernodes above the tree cut, as a share of all, how many
  // of those supernodes the threads share, and of how many of those the
  // threads also share the Cholesky of the diagonal block (the larger ones).
  double top_share() const { return top_flops_ / total_flops_; }
  int shared_supernodes() const;
  int shared_diagonals() const;

 private:
  struct Update {
    int descendant;
    int first, end;  // rows of the descendant that fall in this supernode's columns
  };
  // A run of consecutive supernodes above the cut, factored by one thread
  // (light) or by all together (one heavy supernode).
  struct TopStep {
    int begin, end;
    bool shared;
    std::vector<int> update_shares;  // shared: threads + 1 offsets into the updates
  };
  struct Workspace {
    base::LargeVector<double> update;   // one descendant's update block
    base::LargeVector<double> partial;  // a thread's sum of shared updates (threads 1..)
    std::vector<int> position;          // row -> position in the current supernode
    std::vector<int> relative;          // descendant row -> position in the current supernode
  };

  int columns(int s) const { return first_column_[s + 1] - first_column_[s]; }
  int row_count(int s) const { return row_pointer_[s + 1] - row_pointer_[s]; }

  void build_entry_map(const cholmod_factor& symbolic, const BlockSparseMatrix& S);
  void build_updates();
  void cut_tree(const std::vector<double>& flops);
  void plan_top_steps(const std::vector<double>& flops);
  TopStep shared_step(int k, int s) const;

  void assemble(int s, const double* S_values, double* block) const;
  void mark_rows(int s, Workspace& w) const;
  void apply_updates(int s, int begin, int end, const double* L, double* block, Workspace& w) const;
  bool factor_diagonal(int s, double* block) const;
  bool factor_diagonal_shared(int s, double* block, int t, int team, int step,
                              std::atomic<int>& failed_at) const;
  void solve_rows_below(int s, double* block, int first, int end) const;
  bool factor_alone(int s, const double* S_values, double* L, Workspace& w) const;
  void forward_solve(int s, const double* L, double* y, double* scratch) const;
  void backward_solve(int s, const double* L, double* x, double* scratch) const;

  int n_ = 0, supernodes_ = 0, threads_ = 1, most_rows_ = 0;
  std::vector<int> first_column_, row_pointer_, rows_;
  std::vector<long> value_pointer_;
  std::vector<int> supernode_of_;
  // Entries of S's upper triangle grouped by the supernode holding them:
  // value index into S and offset into that supernode's block.
  std::vector<int> entry_begin_, entry_source_, entry_target_;
  std::vector<int> update_begin_;
  std::vector<Update> updates_;
  std::vector<double> update_flops_;  // parallel to updates_
  std::vector<std::vector<int>> thread_supernodes_;
  std::vector<TopStep> top_steps_;
  std::vector<int> top_supernodes_;
  double top_flops_ = 0, total_flops_ = 1;
  std::vector<Workspace> workspace_;
};

}  // namespace alidade::lsq
