// A symmetric positive definite block-sparse system with the structure of
// an aerial block's reduced camera system, for the linear-solver tests:
// blocks on a grid coupled with their eight neighbours, plus one global
// block coupled with all of them.
#pragma once

#include "alidade/lsq/detail/block_sparse_matrix.hpp"

#include <vector>

namespace alidade::testing {

// Blocks of `cell_size` (2 unless given) on a rows x columns grid, each coupled with its eight
// neighbours (the photo-to-photo pattern of an aerial block after the tie
// points are eliminated), plus one block of size 3 coupled with all of them
// (a block-global parameter such as a lever arm), flagged to be ordered last.
struct Grid {
  lsq::BlockSparseMatrix matrix;
  std::vector<bool> order_last;
};

inline Grid make_grid(int rows, int columns, int cell_size = 2) {
  const int cells = rows * columns;
  std::vector<int> sizes(cells, cell_size);
  sizes.push_back(3);
  std::vector<std::vector<int>> upper(cells + 1);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c)
      for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc) {
          const int rr = r + dr, cc = c + dc, here = r * columns + c, there = rr * columns + cc;
          if (rr >= 0 && rr < rows && cc >= 0 && cc < columns && there < here)
            upper[here].push_back(there);
        }
  for (int b = 0; b < cells; ++b) upper[cells].push_back(b);
  std::vector<bool> last(cells + 1, false);
  last[cells] = true;
  Grid grid{lsq::BlockSparseMatrix(sizes, upper), last};
  // Symmetric off-diagonal entries in [-0.07, -0.01]; diagonals that exceed
  // their row's sum of them (a cell row has at most 9 cell_size + 2
  // off-diagonal entries, below 10 / 0.07 for cell sizes up to 15; the global
  // rows cell_size cells + 2): strictly diagonally dominant, so positive
  // definite and well conditioned.
  lsq::BlockSparseMatrix& S = grid.matrix;
  for (int c = 0; c < S.block_count(); ++c)
    for (int r : S.column_blocks(c)) {
      auto block = S.block(r, c);
      for (int i = 0; i < block.rows(); ++i)
        for (int j = 0; j < block.cols(); ++j) {
          const int a = S.block_start(r) + i, b = S.block_start(c) + j;
          block(i, j) = a == b ? (c == cells ? 0.07 * (cell_size * cells + 2) + 10 : 10)
                               : -0.01 * (1 + (a + b + (a * b) % 3) % 7);
        }
    }
  return grid;
}

// A chain of `length` blocks of size 2, each coupled with the next (a
// single strip), plus the global block.
inline Grid make_strip(int length) {
  return make_grid(1, length);
}

}  // namespace alidade::testing
