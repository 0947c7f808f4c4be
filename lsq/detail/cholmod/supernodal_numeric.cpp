// Tree-parallel left-looking supernodal Cholesky; see supernodal_numeric.hpp.
#include "alidade/lsq/detail/cholmod/supernodal_numeric.hpp"

#include "alidade/lsq/detail/blas.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace alidade::lsq {
namespace {

// A supernode above the cut whose own and incoming work is at least this many
// flops is shared by the threads; a lighter one would spend much of its time
// in the four barriers that sharing it takes, so one thread factors it alone
// (the rate and barrier cost behind the figure: bench/README.md,
// "Factorisation settings").
constexpr double kSharedFlops = 2e6;
// The cut is balanced when no thread holds more than this times an even share.
constexpr double kBalance = 1.05;
// A shared supernode's diagonal block of at least this many columns is
// factored by the whole team, in panels of kPanel columns; a smaller one by
// one thread (its dpotrf is then a small part of the step).
constexpr int kPanel = 128;
constexpr int kSharedDiagonalColumns = 2 * kPanel;

}  // namespace

SupernodalNumeric::SupernodalNumeric(const cholmod_factor& symbolic, const BlockSparseMatrix& S,
                                     int threads)
    : n_(static_cast<int>(symbolic.n)),
      supernodes_(static_cast<int>(symbolic.nsuper)),
      threads_(std::max(1, threads)) {
  if (!symbolic.is_super || symbolic.itype != CHOLMOD_INT)
    throw std::logic_error("supernodal numeric factorisation: needs a supernodal int factor");
  const int* super = static_cast<const int*>(symbolic.super);
  const int* pi = static_cast<const int*>(symbolic.pi);
  const int* px = static_cast<const int*>(symbolic.px);
  const int* ls = static_cast<const int*>(symbolic.s);
  first_column_.assign(super, super + supernodes_ + 1);
  row_pointer_.assign(pi, pi + supernodes_ + 1);
  rows_.assign(ls, ls + pi[supernodes_]);
  value_pointer_.assign(px, px + supernodes_ + 1);
  supernode_of_.resize(n_);
  for (int s = 0; s < supernodes_; ++s)
    std::fill(supernode_of_.begin() + super[s], supernode_of_.begin() + super[s + 1], s);

  build_entry_map(symbolic, S);
  build_updates();

  // Flops of each supernode: its own Cholesky and triangular solve, and the
  // updates it receives.
  std::vector<double> flops(supernodes_);
  for (int s = 0; s < supernodes_; ++s) {
    const double c = columns(s), below = row_count(s) - columns(s);
    flops[s] = c * c * c / 3 + below * c * c;
  }
  update_flops_.resize(updates_.size());
  for (int s = 0; s < supernodes_; ++s)
    for (int u = update_begin_[s]; u < update_begin_[s + 1]; ++u) {
      const Update& up = updates_[u];
      const double k = columns(up.descendant), m1 = up.end - up.first,
                   m2 = row_count(up.descendant) - up.first;
      update_flops_[u] = k * m1 * m1 + 2 * k * m1 * (m2 - m1);
      flops[s] += update_flops_[u];
    }
  cut_tree(flops);

  long update_size = 0, partial_size = 0;
  int most_rows = 0;
  for (const Update& up : updates_)
    update_size = std::max(
        update_size, static_cast<long>(up.end - up.first) * (row_count(up.descendant) - up.first));
  for (int s = 0; s < supernodes_; ++s) most_rows = std::max(most_rows, row_count(s));
  most_rows_ = most_rows;
  for (const TopStep& step : top_steps_)
    if (step.shared) {
      const int s = top_supernodes_[step.begin];
      partial_size = std::max(partial_size, static_cast<long>(row_count(s)) * columns(s));
    }
  workspace_.resize(threads_);
  for (int t = 0; t < threads_; ++t) {
    workspace_[t].update.resize(update_size);
    if (t > 0) workspace_[t].partial.resize(partial_size);
    workspace_[t].position.resize(n_);
    workspace_[t].relative.resize(most_rows);
  }
}

// Each entry (i, j), i <= j, of S's upper triangle is entry
// (max, min)(p^-1 i, p^-1 j) of the permuted lower triangle, which lies in
// the block of the supernode holding that column.
void SupernodalNumeric::build_entry_map(const cholmod_factor& symbolic,
                                        const BlockSparseMatrix& S) {
  const int* perm = static_cast<const int*>(symbolic.Perm);
  std::vector<int> inverse(n_);
  for (int k = 0; k < n_; ++k) inverse[perm[k]] = k;
  const auto& column_pointer = S.column_pointers();
  const auto& row_index = S.row_indices();
  std::vector<int> supernode_of_entry(row_index.size(), -1), target(row_index.size());
  entry_begin_.assign(supernodes_ + 1, 0);
  for (int j = 0; j < n_; ++j)
    for (int p = column_pointer[j]; p < column_pointer[j + 1]; ++p) {
      const int i = row_index[p];
      if (i > j) continue;  // the lower half of a stored diagonal block
      const int a = inverse[i], b = inverse[j];
      const int column = std::min(a, b), row = std::max(a, b);
      const int s = supernode_of_[column];
      const int* begin = rows_.data() + row_pointer_[s];
      const int* end = rows_.data() + row_pointer_[s + 1];
      const int* at = row < first_column_[s + 1] ? begin + (row - first_column_[s])
                                                 : std::lower_bound(begin + columns(s), end, row);
      if (at == end || *at != row)
        throw std::logic_error("supernodal numeric factorisation: entry outside the factor");
      supernode_of_entry[p] = s;
      target[p] = (column - first_column_[s]) * row_count(s) + static_cast<int>(at - begin);
      ++entry_begin_[s + 1];
    }
  std::partial_sum(entry_begin_.begin(), entry_begin_.end(), entry_begin_.begin());
  entry_source_.resize(entry_begin_.back());
  entry_target_.resize(entry_begin_.back());
  std::vector<int> next(entry_begin_.begin(), entry_begin_.end() - 1);
  for (size_t p = 0; p < row_index.size(); ++p) {
    const int s = supernode_of_entry[p];
    if (s < 0) continue;
    entry_source_[next[s]] = static_cast<int>(p);
    entry_target_[next[s]++] = target[p];
  }
}

// The rows of descendant d below its own columns, split by the supernode
// whose columns they are: one update of that supernode each, listed in
// ascending d.
void SupernodalNumeric::build_updates() {
  auto for_each_update = [&](auto&& visit) {
    for (int d = 0; d < supernodes_; ++d) {
      const int begin = row_pointer_[d], end = row_pointer_[d + 1];
      for (int r = begin + columns(d); r < end;) {
        const int s = supernode_of_[rows_[r]];
        int r2 = r;
        while (r2 < end && rows_[r2] < first_column_[s + 1]) ++r2;
        visit(s, Update{d, r - begin, r2 - begin});
        r = r2;
      }
    }
  };
  update_begin_.assign(supernodes_ + 1, 0);
  for_each_update([&](int s, const Update&) { ++update_begin_[s + 1]; });
  std::partial_sum(update_begin_.begin(), update_begin_.end(), update_begin_.begin());
  updates_.resize(update_begin_.back());
  std::vector<int> next(update_begin_.begin(), update_begin_.end() - 1);
  for_each_update([&](int s, const Update& up) { updates_[next[s]++] = up; });
}

void SupernodalNumeric::cut_tree(const std::vector<double>& flops) {
  // The parent of a supernode holds the first row below its columns, so
  // parents come after their children.
  std::vector<int> parent(supernodes_, -1);
  std::vector<std::vector<int>> children(supernodes_);
  std::vector<double> subtree(flops);
  std::vector<int> cut;
  for (int s = 0; s < supernodes_; ++s) {
    if (row_count(s) > columns(s)) {
      parent[s] = supernode_of_[rows_[row_pointer_[s] + columns(s)]];
      children[parent[s]].push_back(s);
      subtree[parent[s]] += subtree[s];
    } else {
      cut.push_back(s);
    }
  }
  total_flops_ = std::max(1.0, std::accumulate(flops.begin(), flops.end(), 0.0));

  std::vector<bool> above_cut(supernodes_, false);
  std::vector<int> bin_of_root;
  for (;;) {
    std::sort(cut.begin(), cut.end(), [&](int a, int b) {
      return subtree[a] != subtree[b] ? subtree[a] > subtree[b] : a < b;
    });
    std::vector<double> load(threads_, 0.0);
    bin_of_root.clear();
    for (int root : cut) {
      const int bin = static_cast<int>(std::min_element(load.begin(), load.end()) - load.begin());
      load[bin] += subtree[root];
      bin_of_root.push_back(bin);
    }
    const double cut_flops = std::accumulate(load.begin(), load.end(), 0.0);
    const double heaviest_bin = *std::max_element(load.begin(), load.end());
    if (threads_ == 1 || cut.empty() || heaviest_bin <= kBalance * cut_flops / threads_) break;
    const int heaviest = cut.front();
    if (children[heaviest].empty()) break;
    above_cut[heaviest] = true;
    cut.erase(cut.begin());
    cut.insert(cut.end(), children[heaviest].begin(), children[heaviest].end());
  }

  std::vector<int> owner(supernodes_, -1);
  for (size_t k = 0; k < cut.size(); ++k) owner[cut[k]] = bin_of_root[k];
  for (int s = supernodes_ - 1; s >= 0; --s)
    if (owner[s] < 0 && !above_cut[s] && parent[s] >= 0) owner[s] = owner[parent[s]];
  thread_supernodes_.assign(threads_, {});
  top_supernodes_.clear();
  top_flops_ = 0;
  for (int s = 0; s < supernodes_; ++s) {
    if (above_cut[s]) {
      top_supernodes_.push_back(s);
      top_flops_ += flops[s];
    } else {
      thread_supernodes_[owner[s]].push_back(s);
    }
  }

  plan_top_steps(flops);
}

// Groups the supernodes above the cut into steps: a heavy one (kSharedFlops
// or more) is a step of its own shared by the threads, consecutive light ones
// are one step for one thread.
void SupernodalNumeric::plan_top_steps(const std::vector<double>& flops) {
  top_steps_.clear();
  for (int k = 0; k < static_cast<int>(top_supernodes_.size()); ++k) {
    const int s = top_supernodes_[k];
    if (threads_ > 1 && flops[s] >= kSharedFlops)
      top_steps_.push_back(shared_step(k, s));
    else if (!top_steps_.empty() && !top_steps_.back().shared)
      top_steps_.back().end = k + 1;
    else
      top_steps_.push_back(TopStep{k, k + 1, false, {}});
  }
}

// The step of heavy supernode s (the k-th above the cut): its updates split
// into one share per thread of about equal flops.
SupernodalNumeric::TopStep SupernodalNumeric::shared_step(int k, int s) const {
  TopStep step{k, k + 1, true, {}};
  const int begin = update_begin_[s], end = update_begin_[s + 1];
  const double share =
      std::accumulate(update_flops_.begin() + begin, update_flops_.begin() + end, 0.0) / threads_;
  step.update_shares.push_back(begin);
  double sum = 0;
  for (int u = begin; u < end; ++u) {
    sum += update_flops_[u];
    while (static_cast<int>(step.update_shares.size()) < threads_ &&
           sum >= share * static_cast<double>(step.update_shares.size()))
      step.update_shares.push_back(u + 1);
  }
  while (static_cast<int>(step.update_shares.size()) <= threads_) step.update_shares.push_back(end);
  return step;
}

int SupernodalNumeric::shared_supernodes() const {
  return static_cast<int>(std::count_if(top_steps_.begin(), top_steps_.end(),
                                        [](const TopStep& step) { return step.shared; }));
}

int SupernodalNumeric::shared_diagonals() const {
  return static_cast<int>(
      std::count_if(top_steps_.begin(), top_steps_.end(), [&](const TopStep& step) {
        return step.shared && columns(top_supernodes_[step.begin]) >= kSharedDiagonalColumns;
      }));
}

void SupernodalNumeric::assemble(int s, const double* S_values, double* block) const {
  std::fill_n(block, static_cast<long>(row_count(s)) * columns(s), 0.0);
  for (int e = entry_begin_[s]; e < entry_begin_[s + 1]; ++e)
    block[entry_target_[e]] = S_values[entry_source_[e]];
}

void SupernodalNumeric::mark_rows(int s, Workspace& w) const {
  const int* rows = rows_.data() + row_pointer_[s];
  for (int r = 0; r < row_count(s); ++r) w.position[rows[r]] = r;
}

// block -= sum over updates [begin, end) of s of  [L_Jd; L_Rd] L_Jd^T,
// each formed densely (dsyrk on the rows in J, dgemm below) and scattered
// through the positions mark_rows recorded.
void SupernodalNumeric::apply_updates(int s, int begin, int end, const double* L, double* block,
                                      Workspace& w) const {
  const int first = first_column_[s], rows_s = row_count(s);
  const double one = 1, zero = 0;
  double* C = w.update.data();
  for (int u = begin; u < end; ++u) {
    const Update& up = updates_[u];
    const int d = up.descendant;
    int rows_d = row_count(d), columns_d = columns(d);
    int m1 = up.end - up.first, m2 = rows_d - up.first;
    const double* A = L + value_pointer_[d] + up.first;
    dsyrk_("L", "N", &m1, &columns_d, &one, A, &rows_d, &zero, C, &m2);
    if (m2 > m1) {
      int m3 = m2 - m1;
      dgemm_("N", "T", &m3, &m1, &columns_d, &one, A + m1, &rows_d, A, &rows_d, &zero, C + m1, &m2);
    }
    const int* rows = rows_.data() + row_pointer_[d] + up.first;
    int* relative = w.relative.data();
    for (int i = 0; i < m2; ++i) relative[i] = w.position[rows[i]];
    for (int j = 0; j < m1; ++j) {
      double* column = block + static_cast<long>(rows[j] - first) * rows_s;
      const double* c = C + static_cast<long>(j) * m2;
      for (int i = j; i < m2; ++i) column[relative[i]] -= c[i];
    }
  }
}

bool SupernodalNumeric::factor_diagonal(int s, double* block) const {
  int c = columns(s), rows = row_count(s), info = 0;
  dpotrf_("L", &c, block, &rows, &info);
  return info == 0;
}

// Right-looking blocked Cholesky of the diagonal block by the team: thread 0
// factors each panel's diagonal part, the threads share the solve of the
// panel's rows below it (by rows) and the update of the trailing columns
// (by columns of equal work: column j of an m-column trailing triangle has
// m - j rows). Every thread of the team calls it; on a failed pivot
// `failed_at` becomes `step` and all of them return false.
bool SupernodalNumeric::factor_diagonal_shared(int s, double* block, int t, int team, int step,
                                               std::atomic<int>& failed_at) const {
  const int c = columns(s), ld = row_count(s);
  const double one = 1, minus_one = -1;
  const auto work_split = [team](int m, int i) {
    return static_cast<int>(std::lround(m * (1 - std::sqrt(1 - static_cast<double>(i) / team))));
  };
  for (int k = 0; k < c; k += kPanel) {
    const int kb = std::min(kPanel, c - k), m = c - k - kb;
    double* panel = block + k + static_cast<long>(k) * ld;
    if (t == 0) {
      int info = 0;
      dpotrf_("L", &kb, panel, &ld, &info);
      if (info != 0) failed_at = step;
    }
#pragma omp barrier
    if (failed_at <= step) return false;
    if (m == 0) break;
    const int first = m * t / team, rows = m * (t + 1) / team - first;
    if (rows > 0) dtrsm_("R", "L", "T", "N", &rows, &kb, &one, panel, &ld, panel + kb + first, &ld);
#pragma omp barrier
    const int j0 = work_split(m, t), n = work_split(m, t + 1) - j0, below = m - j0 - n;
    const double* L21 = panel + kb;
    double* C = block + (k + kb + j0) + static_cast<long>(k + kb + j0) * ld;
    if (n > 0) {
      dsyrk_("L", "N", &n, &kb, &minus_one, L21 + j0, &ld, &one, C, &ld);
      if (below > 0)
        dgemm_("N", "T", &below, &n, &kb, &minus_one, L21 + j0 + n, &ld, L21 + j0, &ld, &one, C + n,
               &ld);
    }
#pragma omp barrier
  }
  return true;
}

// L_RJ <- L_RJ L_JJ^-T for the block rows [first, end) of supernode s.
void SupernodalNumeric::solve_rows_below(int s, double* block, int first, int end) const {
  int m = end - first, c = columns(s), rows = row_count(s);
  if (m <= 0) return;
  const double one = 1;
  dtrsm_("R", "L", "T", "N", &m, &c, &one, block, &rows, block + first, &rows);
}

bool SupernodalNumeric::factor_alone(int s, const double* S_values, double* L, Workspace& w) const {
  double* block = L + value_pointer_[s];
  assemble(s, S_values, block);
  mark_rows(s, w);
  apply_updates(s, update_begin_[s], update_begin_[s + 1], L, block, w);
  if (!factor_diagonal(s, block)) return false;
  solve_rows_below(s, block, columns(s), row_count(s));
  return true;
}

// y_J <- L_JJ^-1 (y_J - sum_d L_Jd y_d), the descendants' rows in J
// gathered through their updates (one dgemv each).
void SupernodalNumeric::forward_solve(int s, const double* L, double* y, double* scratch) const {
  const int first = first_column_[s];
  const double one = 1, zero = 0;
  const int inc = 1;
  for (int u = update_begin_[s]; u < update_begin_[s + 1]; ++u) {
    const Update& up = updates_[u];
    const int d = up.descendant;
    int m1 = up.end - up.first, columns_d = columns(d), rows_d = row_count(d);
    dgemv_("N", &m1, &columns_d, &one, L + value_pointer_[d] + up.first, &rows_d,
           y + first_column_[d], &inc, &zero, scratch, &inc);
    const int* rows = rows_.data() + row_pointer_[d] + up.first;
    for (int i = 0; i < m1; ++i) y[rows[i]] -= scratch[i];
  }
  int c = columns(s), rows_s = row_count(s);
  dtrsv_("L", "N", "N", &c, L + value_pointer_[s], &rows_s, y + first, &inc);
}

// x_J <- L_JJ^-T (x_J - L_RJ^T x_R), x_R gathered from the ancestors.
void SupernodalNumeric::backward_solve(int s, const double* L, double* x, double* scratch) const {
  int c = columns(s), rows_s = row_count(s), below = rows_s - c;
  const double one = 1, minus_one = -1;
  const int inc = 1;
  double* x_J = x + first_column_[s];
  if (below > 0) {
    const int* rows = rows_.data() + row_pointer_[s] + c;
    for (int r = 0; r < below; ++r) scratch[r] = x[rows[r]];
    dgemv_("T", &below, &c, &minus_one, L + value_pointer_[s] + c, &rows_s, scratch, &inc, &one,
           x_J, &inc);
  }
  dtrsv_("L", "T", "N", &c, L + value_pointer_[s], &rows_s, x_J, &inc);
}

void SupernodalNumeric::solve(const double* L, const int* permutation, double* b) const {
  std::vector<double> y(n_);
  for (int k = 0; k < n_; ++k) y[k] = b[permutation[k]];
#pragma omp parallel num_threads(threads_)
  {
    const int t = omp_get_thread_num(), team = omp_get_num_threads();
    std::vector<double> scratch(std::max(1, most_rows_));
    for (int list = t; list < threads_; list += team)
      for (int s : thread_supernodes_[list]) forward_solve(s, L, y.data(), scratch.data());
#pragma omp barrier
#pragma omp single
    {
      for (int s : top_supernodes_) forward_solve(s, L, y.data(), scratch.data());
      for (auto it = top_supernodes_.rbegin(); it != top_supernodes_.rend(); ++it)
        backward_solve(*it, L, y.data(), scratch.data());
    }
    for (int list = t; list < threads_; list += team) {
      const auto& mine = thread_supernodes_[list];
      for (auto it = mine.rbegin(); it != mine.rend(); ++it)
        backward_solve(*it, L, y.data(), scratch.data());
    }
  }
  for (int k = 0; k < n_; ++k) b[permutation[k]] = y[k];
}

bool SupernodalNumeric::factorize(const BlockSparseMatrix& S, double* L) {
  const double* values = S.values().data();
  // The step at which a pivot failed: -1 in the subtrees, k in top step k.
  // The threads decide to stop on "failed before step k", which a failure
  // in step k or later (written while others may still be deciding) cannot
  // change, so all of them leave the loop at the same step.
  constexpr int kNone = std::numeric_limits<int>::max();
  std::atomic<int> failed_at{kNone};
#pragma omp parallel num_threads(threads_)
  {
    const int t = omp_get_thread_num(), team = omp_get_num_threads();
    Workspace& w = workspace_[t];
    for (int list = t; list < threads_; list += team)
      for (int s : thread_supernodes_[list]) {
        if (failed_at.load(std::memory_order_relaxed) != kNone) break;
        if (!factor_alone(s, values, L, w)) failed_at = -1;
      }
#pragma omp barrier
    for (int k = 0; k < static_cast<int>(top_steps_.size()); ++k) {
      if (failed_at < k) break;
      const TopStep& step = top_steps_[k];
      if (!step.shared) {
        if (t == 0)
          for (int i = step.begin; i < step.end && failed_at == kNone; ++i)
            if (!factor_alone(top_supernodes_[i], values, L, w)) failed_at = k;
#pragma omp barrier
        continue;
      }
      const int s = top_supernodes_[step.begin];
      const int rows = row_count(s), cols = columns(s);
      double* block = L + value_pointer_[s];
      double* target = t == 0 ? block : w.partial.data();
      if (t == 0)
        assemble(s, values, block);
      else
        std::fill_n(target, static_cast<long>(rows) * cols, 0.0);
      mark_rows(s, w);
      for (int share = t; share < threads_; share += team)
        apply_updates(s, step.update_shares[share], step.update_shares[share + 1], L, target, w);
#pragma omp barrier
      for (int c = t; c < cols; c += team)
        for (int u = 1; u < team; ++u) {
          const double* partial = workspace_[u].partial.data() + static_cast<long>(c) * rows;
          double* column = block + static_cast<long>(c) * rows;
          for (int r = c; r < rows; ++r) column[r] += partial[r];
        }
#pragma omp barrier
      if (cols >= kSharedDiagonalColumns) {
        if (!factor_diagonal_shared(s, block, t, team, k, failed_at)) break;
      } else {
        if (t == 0 && !factor_diagonal(s, block)) failed_at = k;
#pragma omp barrier
        if (failed_at <= k) break;
      }
      const int below = rows - cols;
      solve_rows_below(s, block, cols + below * t / team, cols + below * (t + 1) / team);
#pragma omp barrier
    }
  }
  return failed_at == kNone;
}

}  // namespace alidade::lsq
