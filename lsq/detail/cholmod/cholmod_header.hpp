// A cholmod_sparse header over a BlockSparseMatrix's arrays (no copy): the
// upper triangle in compressed columns (stype = 1), valid while the matrix
// lives and keeps its pattern.
#pragma once

#include "alidade/lsq/detail/block_sparse_matrix.hpp"

#include <cholmod.h>

namespace alidade::lsq {

inline cholmod_sparse cholmod_header(const BlockSparseMatrix& S) {
  cholmod_sparse A{};
  A.nrow = A.ncol = static_cast<size_t>(S.scalar_size());
  A.nzmax = static_cast<size_t>(S.nonzero_count());
  A.p = const_cast<int*>(S.column_pointers().data());
  A.i = const_cast<int*>(S.row_indices().data());
  A.x = const_cast<double*>(S.values().data());
  A.stype = 1;
  A.itype = CHOLMOD_INT;
  A.xtype = CHOLMOD_REAL;
  A.dtype = CHOLMOD_DOUBLE;
  A.sorted = 1;
  A.packed = 1;
  return A;
}

}  // namespace alidade::lsq
