// A block of S^-1 by solves restricted to the elimination tree above its
// indices; see inverse_block.hpp.
#include "alidade/lsq/detail/inverse_block.hpp"

#include "alidade/lsq/detail/blas.hpp"

#include <algorithm>

namespace alidade::lsq {

namespace {

// The supernodes of T (ascending) and, for each factor row on T, its row in
// the dense blocks of the right-hand sides (the rows of T in factor order).
struct TreePaths {
  std::vector<int> supernodes;
  std::vector<int> compact_row;  // factor row -> row of Y, -1 off T
  int rows = 0;
};

int columns(const SupernodalFactor& f, int s) {
  return f.first_column[s + 1] - f.first_column[s];
}
int row_count(const SupernodalFactor& f, int s) {
  return f.row_pointer[s + 1] - f.row_pointer[s];
}

int parent(const SupernodalFactor& f, int s) {
  if (row_count(f, s) == columns(f, s)) return -1;
  return f.supernode_of[f.rows[f.row_pointer[s] + columns(f, s)]];
}

TreePaths tree_paths(const SupernodalFactor& f, const std::vector<int>& factor_rows) {
  std::vector<char> on_paths(f.supernodes(), 0);
  for (const int k : factor_rows)
    for (int s = f.supernode_of[k]; s >= 0 && !on_paths[s]; s = parent(f, s)) on_paths[s] = 1;
  TreePaths paths;
  paths.compact_row.assign(f.n, -1);
  for (int s = 0; s < f.supernodes(); ++s) {
    if (!on_paths[s]) continue;
    paths.supernodes.push_back(s);
    for (int j = f.first_column[s]; j < f.first_column[s + 1]; ++j)
      paths.compact_row[j] = paths.rows++;
  }
  return paths;
}

// Y_J <- L_JJ^-1 Y_J and Y_R <- Y_R - L_RJ Y_J for supernode s; Y holds
// `width` right-hand sides, `below` is room for the rows R.
void forward_step(const SupernodalFactor& f, const TreePaths& paths, int s, double* Y, int width,
                  std::vector<double>& below) {
  int c = columns(f, s), r = row_count(f, s), b = r - c, ld = paths.rows, k = width;
  const double* L = f.values + f.value_pointer[s];
  double* Y_J = Y + paths.compact_row[f.first_column[s]];
  const double one = 1, zero = 0;
  dtrsm_("L", "L", "N", "N", &c, &k, &one, L, &r, Y_J, &ld);
  if (b == 0) return;
  below.resize(static_cast<std::size_t>(b) * k);
  dgemm_("N", "N", &b, &k, &c, &one, L + c, &r, Y_J, &ld, &zero, below.data(), &b);
  const int* rows = f.rows.data() + f.row_pointer[s] + c;
  for (int column = 0; column < k; ++column)
    for (int i = 0; i < b; ++i)
      Y[paths.compact_row[rows[i]] + static_cast<long>(column) * ld] -=
          below[i + static_cast<std::size_t>(column) * b];
}

// X_J <- L_JJ^-T (Y_J - L_RJ^T X_R) for supernode s, X_R already solved.
void backward_step(const SupernodalFactor& f, const TreePaths& paths, int s, double* Y, int width,
                   std::vector<double>& below) {
  int c = columns(f, s), r = row_count(f, s), b = r - c, ld = paths.rows, k = width;
  const double* L = f.values + f.value_pointer[s];
  double* X_J = Y + paths.compact_row[f.first_column[s]];
  const double one = 1, minus_one = -1;
  if (b > 0) {
    below.resize(static_cast<std::size_t>(b) * k);
    const int* rows = f.rows.data() + f.row_pointer[s] + c;
    for (int column = 0; column < k; ++column)
      for (int i = 0; i < b; ++i)
        below[i + static_cast<std::size_t>(column) * b] =
            Y[paths.compact_row[rows[i]] + static_cast<long>(column) * ld];
    dgemm_("T", "N", &c, &k, &b, &minus_one, L + c, &r, below.data(), &b, &one, X_J, &ld);
  }
  dtrsm_("L", "L", "T", "N", &c, &k, &one, L, &r, X_J, &ld);
}

// Columns first .. first + width of the block: S^-1 e_j for those indices, read at all of them.
void solve_group(const SupernodalFactor& f, const TreePaths& paths,
                 const std::vector<int>& factor_rows, int first, int width, Eigen::MatrixXd& out) {
  Eigen::MatrixXd Y = Eigen::MatrixXd::Zero(paths.rows, width);
  for (int column = 0; column < width; ++column)
    Y(paths.compact_row[factor_rows[first + column]], column) = 1;
  std::vector<double> below;
  for (const int s : paths.supernodes) forward_step(f, paths, s, Y.data(), width, below);
  for (auto it = paths.supernodes.rbegin(); it != paths.supernodes.rend(); ++it)
    backward_step(f, paths, *it, Y.data(), width, below);
  for (int column = 0; column < width; ++column)
    for (std::size_t a = 0; a < factor_rows.size(); ++a)
      out(static_cast<Eigen::Index>(a), first + column) =
          Y(paths.compact_row[factor_rows[a]], column);
}

}  // namespace

Eigen::MatrixXd inverse_block(const SupernodalFactor& factor,
                              const std::vector<int>& factor_position,
                              const std::vector<int>& indices, int threads) {
  std::vector<int> factor_rows;
  factor_rows.reserve(indices.size());
  for (const int j : indices) factor_rows.push_back(factor_position[j]);
  const TreePaths paths = tree_paths(factor, factor_rows);
  const int n = static_cast<int>(indices.size());
  Eigen::MatrixXd out(n, n);
  const int groups = (n + kInverseBlockColumns - 1) / kInverseBlockColumns;
#pragma omp parallel for schedule(dynamic, 1) num_threads(std::max(1, threads))
  for (int g = 0; g < groups; ++g) {
    const int first = g * kInverseBlockColumns;
    solve_group(factor, paths, factor_rows, first, std::min(kInverseBlockColumns, n - first), out);
  }
  return out;
}

}  // namespace alidade::lsq
