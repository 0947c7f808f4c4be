// Pattern construction and block lookup; see block_sparse_matrix.hpp.
#include "alidade/lsq/detail/block_sparse_matrix.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace alidade::lsq {

BlockSparseMatrix::BlockSparseMatrix(std::vector<int> block_sizes,
                                     std::vector<std::vector<int>> upper_neighbours)
    : block_size_(std::move(block_sizes)) {
  const int nb = block_count();
  block_start_.resize(nb);
  std::int64_t start = 0;
  for (int b = 0; b < nb; ++b) {
    block_start_[b] = static_cast<int>(start);
    start += block_size_[b];
  }
  if (start > std::numeric_limits<int>::max())
    throw std::length_error("BlockSparseMatrix: too many unknowns for 32-bit indices");
  scalar_size_ = static_cast<int>(start);
  scalar_block_.resize(scalar_size_);
  for (int b = 0; b < nb; ++b)
    std::fill_n(scalar_block_.begin() + block_start_[b], block_size_[b], b);

  column_blocks_.resize(nb);
  column_block_offset_.resize(nb);
  column_rows_.resize(nb);
  std::int64_t nnz = 0;
  for (int c = 0; c < nb; ++c) {
    auto& rows = column_blocks_[c];
    rows = std::move(upper_neighbours[c]);
    rows.push_back(c);
    std::sort(rows.begin(), rows.end());
    rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
    if (rows.back() != c)
      throw std::invalid_argument("BlockSparseMatrix: neighbour below diagonal");
    auto& offsets = column_block_offset_[c];
    offsets.resize(rows.size());
    int r_offset = 0;
    for (size_t k = 0; k < rows.size(); ++k) {
      offsets[k] = r_offset;
      r_offset += block_size_[rows[k]];
    }
    column_rows_[c] = r_offset;
    nnz += static_cast<std::int64_t>(r_offset) * block_size_[c];
  }
  if (nnz > std::numeric_limits<int>::max())
    throw std::length_error("BlockSparseMatrix: too many nonzeros for 32-bit indices");

  column_pointer_.resize(scalar_size_ + 1);
  row_index_.resize(nnz);
  values_.assign(nnz, 0.0);
  int position = 0;
  for (int c = 0; c < nb; ++c) {
    for (int j = 0; j < block_size_[c]; ++j) {
      column_pointer_[block_start_[c] + j] = position;
      for (int r : column_blocks_[c])
        for (int i = 0; i < block_size_[r]; ++i) row_index_[position++] = block_start_[r] + i;
    }
  }
  column_pointer_[scalar_size_] = position;
}

std::int64_t BlockSparseMatrix::block_offset(int r, int c) const {
  const auto& rows = column_blocks_[c];
  const auto it = std::lower_bound(rows.begin(), rows.end(), r);
  if (it == rows.end() || *it != r) return -1;
  return column_pointer_[block_start_[c]] + column_block_offset_[c][it - rows.begin()];
}

void BlockSparseMatrix::set_zero() {
  std::fill(values_.begin(), values_.end(), 0.0);
}

Eigen::VectorXd BlockSparseMatrix::multiply(const Eigen::VectorXd& x) const {
  Eigen::VectorXd y = Eigen::VectorXd::Zero(scalar_size_);
  for (int j = 0; j < scalar_size_; ++j)
    for (int k = column_pointer_[j]; k < column_pointer_[j + 1]; ++k) {
      const int i = row_index_[k];
      if (i > j) continue;  // strict lower part of a diagonal block: not part of the matrix
      y[i] += values_[k] * x[j];
      if (i != j) y[j] += values_[k] * x[i];
    }
  return y;
}

double BlockSparseMatrix::coefficient(int i, int j) const {
  if (i > j) std::swap(i, j);
  const int r = scalar_block_[i], c = scalar_block_[j];
  const auto offset = block_offset(r, c);
  if (offset < 0) return 0.0;
  return values_[offset + static_cast<std::int64_t>(j - block_start_[c]) * column_rows_[c] +
                 (i - block_start_[r])];
}

}  // namespace alidade::lsq
