// Supernodal Takahashi sparse inverse subset; see selected_inverse.hpp.
#include "alidade/lsq/detail/selected_inverse.hpp"

#include "alidade/lsq/detail/blas.hpp"

#include <algorithm>
#include <stdexcept>

namespace alidade::lsq {
namespace {

// Z(R, R) (lower triangle and diagonal, column-major with leading dimension
// r) from the supernodes already computed. `local` maps a row to its index
// within the rows of the supernode last scattered into it (`scattered`).
void gather(const SupernodalFactor& f, const base::LargeVector<double>& z, const int* R, int r,
            std::vector<int>& local, int& scattered, double* Z_RR) {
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
    double* out = Z_RR + static_cast<long>(a) * r;
    for (int b = a; b < r; ++b) out[b] = z_column[local[R[b]]];
  }
}

struct Scratch {
  explicit Scratch(int n) : local(n, -1) {}
  std::vector<int> local;
  int scattered = -1;
  std::vector<double> U, Z_RR;
};

// The columns of supernode s of Z, from those of its ancestors (LAPACK and
// BLAS on the supernode's dense blocks):
//   Z_JJ = (L_JJ L_JJ^T)^-1 (dpotri),  U = L_RJ L_JJ^-1 (dtrsm),
//   Z_RJ = -Z_RR U (dsymm),  Z_JJ -= U^T Z_RJ (dgemm).
void invert_supernode(const SupernodalFactor& f, int s, base::LargeVector<double>& z, Scratch& m) {
  int w = f.first_column[s + 1] - f.first_column[s];
  int rows = f.row_pointer[s + 1] - f.row_pointer[s], r = rows - w;
  const double* L = f.values + f.value_pointer[s];
  double* Z = z.data() + f.value_pointer[s];
  for (int j = 0; j < w; ++j) {
    std::fill_n(Z + static_cast<long>(j) * rows, j, 0.0);  // the strict upper triangle
    std::copy_n(L + static_cast<long>(j) * rows + j, w - j, Z + static_cast<long>(j) * rows + j);
  }
  int info = 0;
  dpotri_("L", &w, Z, &rows, &info);  // reads and writes the lower triangle only
  if (info != 0) throw std::runtime_error("takahashi_inverse: singular diagonal block");
  if (r == 0) return;
  const double one = 1, minus_one = -1, zero = 0;
  m.U.resize(static_cast<size_t>(r) * w);
  for (int j = 0; j < w; ++j)
    std::copy_n(L + static_cast<long>(j) * rows + w, r, m.U.data() + static_cast<long>(j) * r);
  dtrsm_("R", "L", "N", "N", &r, &w, &one, L, &rows, m.U.data(), &r);
  m.Z_RR.resize(static_cast<size_t>(r) * r);
  gather(f, z, f.rows.data() + f.row_pointer[s] + w, r, m.local, m.scattered, m.Z_RR.data());
  double* Z_RJ = Z + w;
  dsymm_("L", "L", &r, &w, &minus_one, m.Z_RR.data(), &r, m.U.data(), &r, &zero, Z_RJ, &rows);
  // U^T Z_RJ = -U^T Z_RR U is symmetric: its lower triangle is what Z_JJ needs.
  dgemm_("T", "N", &w, &w, &r, &minus_one, m.U.data(), &r, Z_RJ, &rows, &one, Z, &rows);
  for (int j = 1; j < w; ++j) std::fill_n(Z + static_cast<long>(j) * rows, j, 0.0);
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

base::LargeVector<double> takahashi_inverse(const SupernodalFactor& f) {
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

  // Every entry is written (the strict upper triangles of the diagonal
  // blocks as zeros), so z starts uninitialised.
  base::LargeVector<double> z(f.value_pointer.back());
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
