// Takahashi sparse inverse subset; see selected_inverse.hpp.
#include "lsq/selected_inverse.hpp"

#include <algorithm>
#include <stdexcept>

namespace alidade::lsq {

long factor_position(const SimplicialFactor& f, int i, int j) {
  const int begin = f.column_pointer[j], end = f.column_pointer[j + 1];
  if (i == j) return begin;
  const auto first = f.row_index.begin() + begin + 1, last = f.row_index.begin() + end;
  const auto it = std::lower_bound(first, last, i);
  if (it == last || *it != i) return -1;
  return static_cast<long>(it - f.row_index.begin());
}

std::vector<double> takahashi_inverse(const SimplicialFactor& f) {
  std::vector<double> z(f.value.size(), 0.0);
  std::vector<double> column;  // Z(R_j, j) under construction
  for (int j = f.n - 1; j >= 0; --j) {
    const int begin = f.column_pointer[j] + 1, end = f.column_pointer[j + 1];
    const int m = end - begin;
    column.assign(m, 0.0);
    for (int a = 0; a < m; ++a) {
      const int i = f.row_index[begin + a];
      double sum = 0;
      for (int b = 0; b < m; ++b) {
        const int k = f.row_index[begin + b];
        const long pos = i >= k ? factor_position(f, i, k) : factor_position(f, k, i);
        if (pos < 0) throw std::logic_error("takahashi_inverse: entry outside the factor pattern");
        sum += f.value[begin + b] * z[pos];
      }
      column[a] = -sum;
    }
    double diagonal = 1.0 / f.value[f.column_pointer[j]];
    for (int a = 0; a < m; ++a) {
      diagonal -= f.value[begin + a] * column[a];
      z[begin + a] = column[a];
    }
    z[f.column_pointer[j]] = diagonal;
  }
  return z;
}

}  // namespace alidade::lsq
