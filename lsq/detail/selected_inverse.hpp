// Takahashi's recurrences for the sparse inverse subset, on a supernodal
// Cholesky factor.
//
// Given S = L L^T (L lower triangular), the entries Z = S^-1 on the pattern
// of L follow from Z L = L^-T, whose right-hand side is upper triangular.
// For a supernode (columns J sharing the rows R below them; L_JJ lower
// triangular, L_RJ dense) and U = L_RJ L_JJ^-1:
//     Z_RJ = -Z_RR U,      Z_JJ = L_JJ^-T L_JJ^-1 - U^T Z_RJ,
// supernode by supernode from the last one. Z_RR lies on the pattern (the
// rows R of a supernode form a clique of the filled graph, so they are rows
// of the supernodes that hold the columns R) and is gathered densely; the
// products are dense (LAPACK and BLAS). The full inverse is never formed,
// and the cost is about twice that of the numeric factorisation.
#pragma once

#include "alidade/base/huge_pages.hpp"

#include <vector>

namespace alidade::lsq {

// CHOLMOD's supernodal layout: supernode s holds the columns
// first_column[s] .. first_column[s + 1] - 1; its rows are
// rows[row_pointer[s] .. row_pointer[s + 1]), its own columns first and in
// order, then the rows below in ascending order; its values are a dense
// column-major block with that many rows, starting at value_pointer[s].
struct SupernodalFactor {
  int n = 0;
  std::vector<int> first_column;    // supernodes + 1
  std::vector<int> row_pointer;     // supernodes + 1
  std::vector<int> rows;            // row indices of all supernodes
  std::vector<long> value_pointer;  // supernodes + 1
  std::vector<int> supernode_of;    // column -> its supernode
  const double* values = nullptr;   // L, value_pointer.back() entries

  int supernodes() const { return static_cast<int>(first_column.size()) - 1; }
};

// Z on the pattern of the factor, laid out like its values (entries above
// the diagonal of a supernode's own columns are left zero).
base::LargeVector<double> takahashi_inverse(const SupernodalFactor& factor);

// Position of entry (i, j), i >= j, in the factor's value layout, or -1
// when it is not on the pattern.
long factor_position(const SupernodalFactor& factor, int i, int j);

}  // namespace alidade::lsq
