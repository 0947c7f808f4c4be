// Fill-reducing orderings of a block-sparse normal matrix, computed on its
// block graph (one vertex per parameter block, an edge per nonzero block)
// and expanded to scalar permutations for CHOLMOD.
//
// Two candidates, both with the blocks flagged `order_last` (block-global
// parameters coupled to much of the system) after all others:
// - constrained minimum degree (CAMD): least fill on small and strip-like
//   systems;
// - nested dissection (METIS on the graph of the other blocks): for the
//   two-dimensional neighbourhood of a large photo block, fill and flops grow
//   as n log n and n^1.5 instead of the faster growth of minimum degree.
// The solver analyses both and keeps the one with fewer factorisation flops.
#pragma once

#include "alidade/lsq/detail/block_sparse_matrix.hpp"

#include <cholmod.h>

#include <vector>

namespace alidade::lsq {

enum class BlockOrderingMethod { minimum_degree, nested_dissection };

// "minimum degree (CAMD)" or "nested dissection (METIS)".
const char* block_ordering_name(BlockOrderingMethod method);

// Block permutation: entry k is the block eliminated k-th. Falls back to the
// natural order when CHOLMOD reports a failure.
std::vector<int> block_ordering(const BlockSparseMatrix& S, const std::vector<bool>& order_last,
                                BlockOrderingMethod method, cholmod_common& common);

// The block permutation expanded to the scalar columns of each block.
std::vector<int> scalar_permutation(const BlockSparseMatrix& S,
                                    const std::vector<int>& block_order);

}  // namespace alidade::lsq
