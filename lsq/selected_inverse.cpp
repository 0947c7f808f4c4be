// Takahashi sparse inverse subset; see selected_inverse.hpp.
//
// The recurrences run supernode by supernode: a run of columns J = f..l in
// which every column's pattern is the next column's plus that column
// (R_j = {j + 1} u R_{j+1}) shares the rows R below l. With L_JJ (unit
// lower), L_RJ and D_J of the supernode and U = L_RJ L_JJ^-1,
//     Z_RJ = -Z_RR U,      Z_JJ = L_JJ^-T D_J^-1 L_JJ^-1 - U^T Z_RJ,
// which is the column recurrence of the header written for the block (from
// the rows R of the columns J of Z L = L^-T D^-1, upper triangular). Z_RR
// lies on the pattern (the rows R of a column form a clique of the filled
// graph) and is gathered densely; the products are dense matrix products.
#include "lsq/selected_inverse.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <stdexcept>

namespace alidade::lsq {
namespace {

using Matrix = Eigen::MatrixXd;

// Whether column j + 1 continues the supernode of column j.
bool continues_supernode(const SimplicialFactor& f, int j) {
  const int below_j = f.column_pointer[j + 1] - f.column_pointer[j] - 1;
  const int below_next = f.column_pointer[j + 2] - f.column_pointer[j + 1] - 1;
  return below_j == below_next + 1 && below_j > 0 && f.row_index[f.column_pointer[j] + 1] == j + 1;
}

// Z(R, R) (lower triangle and diagonal) from the columns already computed.
void gather(const SimplicialFactor& f, const std::vector<double>& z, const int* rows, int r,
            Matrix& Z_RR) {
  for (int a = 0; a < r; ++a) {
    const int column = rows[a];
    int p = f.column_pointer[column];
    const int end = f.column_pointer[column + 1];
    Z_RR(a, a) = z[p++];
    for (int b = a + 1; b < r; ++b) {
      while (p < end && f.row_index[p] < rows[b]) ++p;
      if (p == end || f.row_index[p] != rows[b])
        throw std::logic_error("takahashi_inverse: entry outside the factor pattern");
      Z_RR(b, a) = z[p];
    }
  }
}

}  // namespace

long factor_position(const SimplicialFactor& f, int i, int j) {
  const int begin = f.column_pointer[j], end = f.column_pointer[j + 1];
  if (i == j) return begin;
  const auto first = f.row_index.begin() + begin + 1, last = f.row_index.begin() + end;
  const auto it = std::lower_bound(first, last, i);
  if (it == last || *it != i) return -1;
  return static_cast<long>(it - f.row_index.begin());
}

std::vector<double> takahashi_inverse(const SimplicialFactor& f) {
  // Eigen splits products above 50000 flops over the OpenMP threads; for the
  // many mid-sized products here the team start-up and barriers cost more
  // than they save (3x slower with 2 threads), so they run on this thread.
  // nbThreads 0 afterwards is Eigen's default: follow omp_get_max_threads().
  struct SerialProducts {
    SerialProducts() { Eigen::setNbThreads(1); }
    ~SerialProducts() { Eigen::setNbThreads(0); }
  } serial_products;
  std::vector<double> z(f.value.size(), 0.0);
  Matrix L_JJ, L_RJ, U, Z_RR, Z_RJ, Z_JJ, L_inverse;
  int last = f.n - 1;
  while (last >= 0) {
    int first = last;
    while (first > 0 && continues_supernode(f, first - 1)) --first;
    const int w = last - first + 1;
    // The rows below the supernode: those of its last column.
    const int last_begin = f.column_pointer[last];
    const int r = f.column_pointer[last + 1] - last_begin - 1;
    const int* rows = f.row_index.data() + last_begin + 1;
    L_JJ.setIdentity(w, w);
    L_RJ.resize(r, w);
    Eigen::VectorXd D_inverse(w);
    for (int c = 0; c < w; ++c) {
      const int begin = f.column_pointer[first + c];
      D_inverse[c] = 1.0 / f.value[begin];
      for (int k = c + 1; k < w; ++k) L_JJ(k, c) = f.value[begin + k - c];
      for (int a = 0; a < r; ++a) L_RJ(a, c) = f.value[begin + w - c + a];
    }
    L_inverse = L_JJ.triangularView<Eigen::UnitLower>().solve(Matrix::Identity(w, w));
    Z_JJ.noalias() = L_inverse.transpose() * D_inverse.asDiagonal() * L_inverse;
    if (r > 0) {
      U.noalias() = L_RJ * L_inverse;
      Z_RR.resize(r, r);
      gather(f, z, rows, r, Z_RR);
      Z_RJ.noalias() = -(Z_RR.selfadjointView<Eigen::Lower>() * U);
      Z_JJ.noalias() -= U.transpose() * Z_RJ;
    }
    for (int c = 0; c < w; ++c) {
      const int begin = f.column_pointer[first + c];
      for (int k = c; k < w; ++k) z[begin + k - c] = Z_JJ(k, c);
      for (int a = 0; a < r; ++a) z[begin + w - c + a] = Z_RJ(a, c);
    }
    last = first - 1;
  }
  return z;
}

}  // namespace alidade::lsq
