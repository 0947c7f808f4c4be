// Symmetric block-sparse matrix whose pattern is fixed at construction.
//
// Stored as the upper triangle in scalar compressed-column (CSC) form, the
// layout CHOLMOD reads with stype = 1, so the values are assembled in place
// and handed to the factorisation without a copy. Within a block column
// every scalar column has the same rows, so block (r, c), r <= c, is a dense
// column-major submatrix with leading dimension equal to that column's row
// count. Diagonal blocks are stored whole (CHOLMOD ignores the strict lower
// triangle), which keeps every block a plain dense update target.
#pragma once

#include "alidade/base/huge_pages.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace alidade::lsq {

class BlockSparseMatrix {
 public:
  using BlockMap = Eigen::Map<Eigen::MatrixXd, 0, Eigen::OuterStride<>>;

  // `upper_neighbours[c]` lists the block rows r < c coupled with block column
  // c (any order, duplicates allowed); the diagonal blocks are always present.
  BlockSparseMatrix(std::vector<int> block_sizes, std::vector<std::vector<int>> upper_neighbours);

  int block_count() const { return static_cast<int>(block_size_.size()); }
  int block_size(int b) const { return block_size_[b]; }
  int block_start(int b) const { return block_start_[b]; }  // first scalar row/column
  int scalar_size() const { return scalar_size_; }
  std::int64_t nonzero_count() const { return static_cast<std::int64_t>(row_index_.size()); }

  // Offset of block (r, c), r <= c, into values(); -1 when not in the pattern.
  std::int64_t block_offset(int r, int c) const;
  // Leading dimension of the blocks of column c.
  int column_stride(int c) const { return column_rows_[c]; }
  // Block (r, c), r <= c, of `values` (this matrix's values() or a buffer of equal size).
  BlockMap block(double* values, int r, int c) const {
    return BlockMap(values + block_offset(r, c), block_size_[r], block_size_[c],
                    Eigen::OuterStride<>(column_rows_[c]));
  }
  BlockMap block(int r, int c) { return block(values_.data(), r, c); }

  // Block rows of block column c in ascending order (the last one is c).
  const std::vector<int>& column_blocks(int c) const { return column_blocks_[c]; }

  const std::vector<int>& column_pointers() const { return column_pointer_; }
  const std::vector<int>& row_indices() const { return row_index_; }
  base::LargeVector<double>& values() { return values_; }
  const base::LargeVector<double>& values() const { return values_; }
  void set_zero();

  // y = S x for the symmetric matrix (upper triangle as stored).
  Eigen::VectorXd multiply(const Eigen::VectorXd& x) const;

  // Value of scalar entry (i, j) (either triangle); 0 outside the pattern.
  double coefficient(int i, int j) const;

 private:
  std::vector<int> block_size_;
  std::vector<int> block_start_;
  std::vector<int> scalar_block_;  // scalar index -> block
  int scalar_size_ = 0;
  std::vector<std::vector<int>> column_blocks_;
  std::vector<std::vector<int>>
      column_block_offset_;  // parallel to column_blocks_: row offset within column
  std::vector<int> column_rows_;
  std::vector<int> column_pointer_;
  std::vector<int> row_index_;
  base::LargeVector<double> values_;
};

}  // namespace alidade::lsq
