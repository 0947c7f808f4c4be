// Supernodal Takahashi sparse inverse subset; see selected_inverse.hpp.
#include "lsq/selected_inverse.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <stdexcept>

namespace alidade::lsq {
namespace {

using Matrix = Eigen::MatrixXd;
using ConstBlock = Eigen::Map<const Matrix, 0, Eigen::OuterStride<>>;

// Z(R, R) (lower triangle and diagonal) from the supernodes already
// computed. `local` maps a row to its index within the rows of the supernode
// last scattered into it (`scattered`).
void gather(const SupernodalFactor& f, const std::vector<double>& z, const int* R, int r,
            std::vector<int>& local, int& scattered, Matrix& Z_RR) {
  for (int a = 0; a < r; ++a) {
    const int column = R[a];
    const int t = f.supernode_of[column];
    if (t != scattered) {
      for (int k = f.row_pointer[t]; k < f.row_pointer[t + 1]; ++k)
        local[f.rows[k]] = k - f.row_pointer[t];
      scattered = t;
    }
    const int rows_t = f.row_pointer[t + 1] - f.row_pointer[t];
    const double* z_column =
        z.data() + f.value_pointer[t] + static_cast<long>(column - f.first_column[t]) * rows_t;
    for (int b = a; b < r; ++b) Z_RR(b, a) = z_column[local[R[b]]];
  }
}

struct Scratch {
  explicit Scratch(int n) : local(n, -1) {}
  std::vector<int> local;
  int scattered = -1;
  Matrix L_inverse, U, Z_RR, Z_RJ, Z_JJ;
};

// The columns of supernode s of Z, from those of its ancestors.
void invert_supernode(const SupernodalFactor& f, int s, std::vector<double>& z, Scratch& m) {
  const int w = f.first_column[s + 1] - f.first_column[s];
  const int rows = f.row_pointer[s + 1] - f.row_pointer[s], r = rows - w;
  const ConstBlock L(f.values + f.value_pointer[s], rows, w, Eigen::OuterStride<>(rows));
  m.L_inverse = L.topRows(w).triangularView<Eigen::Lower>().solve(Matrix::Identity(w, w));
  m.Z_JJ.noalias() = m.L_inverse.transpose() * m.L_inverse;
  if (r > 0) {
    m.U.noalias() = L.bottomRows(r) * m.L_inverse;
    m.Z_RR.resize(r, r);
    gather(f, z, f.rows.data() + f.row_pointer[s] + w, r, m.local, m.scattered, m.Z_RR);
    m.Z_RJ.noalias() = -(m.Z_RR.selfadjointView<Eigen::Lower>() * m.U);
    m.Z_JJ.noalias() -= m.U.transpose() * m.Z_RJ;
  }
  Eigen::Map<Matrix, 0, Eigen::OuterStride<>> Z(z.data() + f.value_pointer[s], rows, w,
                                                Eigen::OuterStride<>(rows));
  Z.topRows(w).triangularView<Eigen::Lower>() = m.Z_JJ;
  if (r > 0) Z.bottomRows(r) = m.Z_RJ;
}

}  // namespace

long factor_position(const SupernodalFactor& f, int i, int j) {
  const int s = f.supernode_of[j];
  const int first = f.first_column[s], width = f.first_column[s + 1] - first;
  const int begin = f.row_pointer[s], rows = f.row_pointer[s + 1] - begin;
  int row;
  if (i < first + width) {
    row = i - first;
  } else {
    const auto below = f.rows.begin() + begin + width, end = f.rows.begin() + begin + rows;
    const auto it = std::lower_bound(below, end, i);
    if (it == end || *it != i) return -1;
    row = static_cast<int>(it - (f.rows.begin() + begin));
  }
  return f.value_pointer[s] + static_cast<long>(j - first) * rows + row;
}

std::vector<double> takahashi_inverse(const SupernodalFactor& f) {
  // Eigen splits products above 50000 flops over the OpenMP threads; for the
  // many mid-sized products here the team start-up and barriers cost more
  // than they save (3x slower with 2 threads), so each product runs on one
  // thread and the threads share the supernodes instead. nbThreads 0
  // afterwards is Eigen's default: follow omp_get_max_threads().
  struct SerialProducts {
    SerialProducts() { Eigen::setNbThreads(1); }
    ~SerialProducts() { Eigen::setNbThreads(0); }
  } serial_products;
  const int ns = f.supernodes();
  // Level of each supernode in the supernodal elimination tree (roots 0):
  // the parent holds the first row below the supernode's columns. A
  // supernode reads only its ancestors, so those of one level are
  // independent once the levels above are done.
  std::vector<int> level(ns, 0);
  int levels = ns > 0 ? 1 : 0;
  for (int s = ns - 1; s >= 0; --s) {
    const int width = f.first_column[s + 1] - f.first_column[s];
    const int below = f.row_pointer[s] + width;
    for (int k = below + 1; k < f.row_pointer[s + 1]; ++k)
      if (f.rows[k] <= f.rows[k - 1])
        throw std::logic_error("takahashi_inverse: rows of a supernode not ascending");
    if (below < f.row_pointer[s + 1]) {
      level[s] = level[f.supernode_of[f.rows[below]]] + 1;
      levels = std::max(levels, level[s] + 1);
    }
  }
  std::vector<int> level_start(levels + 1, 0), by_level(ns);
  for (int s = 0; s < ns; ++s) ++level_start[level[s] + 1];
  for (int l = 0; l < levels; ++l) level_start[l + 1] += level_start[l];
  std::vector<int> fill(level_start.begin(), level_start.end() - 1);
  for (int s = 0; s < ns; ++s) by_level[fill[level[s]]++] = s;

  std::vector<double> z(f.value_pointer.back(), 0.0);
  // Threads pay off only when the supernodes carry enough work.
  constexpr long kParallelEntries = 200000;
#pragma omp parallel if (f.value_pointer.back() > kParallelEntries)
  {
    Scratch scratch(f.n);
    for (int l = 0; l < levels; ++l) {
#pragma omp for schedule(dynamic, 1)
      for (int k = level_start[l]; k < level_start[l + 1]; ++k)
        invert_supernode(f, by_level[k], z, scratch);
    }
  }
  return z;
}

}  // namespace alidade::lsq
