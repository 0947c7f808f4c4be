// Takahashi's recurrences for the sparse inverse subset.
//
// Given S = L D L^T (L unit lower triangular, simplicial, columns with sorted
// rows, the diagonal first), the entries Z = S^-1 on the pattern of L follow
// column by column from the last one:
//     Z_ij = -sum_{k in R_j} L_kj Z_ik        for i in R_j (rows below j)
//     Z_jj = 1/D_j - sum_{k in R_j} L_kj Z_kj
// where R_j is the row pattern of column j below the diagonal. Every Z_ik
// needed lies on the pattern of L (a property of the elimination tree), so
// the full inverse is never formed. The recurrences run supernode by
// supernode with dense products (selected_inverse.cpp), so the cost is about
// that of the factorisation.
#pragma once

#include <vector>

namespace alidade::lsq {

struct SimplicialFactor {
  int n = 0;
  std::vector<int> column_pointer;  // n + 1
  std::vector<int> row_index;       // per column: diagonal first, then sorted rows below
  std::vector<double> value;        // D_j at the diagonal position, L_ij below
};

// Returns Z on the pattern of the factor, laid out like `factor.value`.
std::vector<double> takahashi_inverse(const SimplicialFactor& factor);

// Position of entry (i, j), i >= j, in the factor's arrays, or -1.
long factor_position(const SimplicialFactor& factor, int i, int j);

}  // namespace alidade::lsq
