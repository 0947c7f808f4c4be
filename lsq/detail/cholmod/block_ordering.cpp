// Fill-reducing block orderings; see block_ordering.hpp.
#include "alidade/lsq/detail/cholmod/block_ordering.hpp"

#include <numeric>

namespace alidade::lsq {
namespace {

// Upper-triangular pattern of the block graph in compressed-column arrays.
struct BlockGraph {
  std::vector<int> column_pointers{0};
  std::vector<int> row_indices;
  std::vector<double> unit_values;  // CHOLMOD wants x even for a pattern

  // Header over the arrays (valid while the graph lives).
  cholmod_sparse header() {
    unit_values.assign(row_indices.size(), 1.0);
    cholmod_sparse G{};
    G.nrow = G.ncol = column_pointers.size() - 1;
    G.nzmax = row_indices.size();
    G.p = column_pointers.data();
    G.i = row_indices.data();
    G.x = unit_values.data();
    G.stype = 1;
    G.itype = CHOLMOD_INT;
    G.xtype = CHOLMOD_PATTERN;
    G.dtype = CHOLMOD_DOUBLE;
    G.sorted = 1;
    G.packed = 1;
    return G;
  }
};

// Graph of the blocks b with `keep[b]`, renumbered in increasing order.
BlockGraph block_graph(const BlockSparseMatrix& S, const std::vector<bool>& keep) {
  std::vector<int> index(S.block_count(), -1);
  int kept = 0;
  for (int b = 0; b < S.block_count(); ++b)
    if (keep[b]) index[b] = kept++;
  BlockGraph graph;
  for (int c = 0; c < S.block_count(); ++c) {
    if (!keep[c]) continue;
    for (int r : S.column_blocks(c))
      if (index[r] >= 0) graph.row_indices.push_back(index[r]);
    graph.column_pointers.push_back(static_cast<int>(graph.row_indices.size()));
  }
  return graph;
}

std::vector<int> camd_order(const BlockSparseMatrix& S, const std::vector<bool>& order_last,
                            cholmod_common& common) {
  const int nb = S.block_count();
  BlockGraph graph = block_graph(S, std::vector<bool>(nb, true));
  cholmod_sparse G = graph.header();
  std::vector<int> constraint(nb), order(nb);
  bool any_last = false;
  for (int b = 0; b < nb; ++b) {
    constraint[b] = order_last[b] ? 1 : 0;
    any_last = any_last || order_last[b];
  }
  if (!cholmod_camd(&G, nullptr, 0, any_last ? constraint.data() : nullptr, order.data(), &common))
    std::iota(order.begin(), order.end(), 0);
  return order;
}

std::vector<int> metis_order(const BlockSparseMatrix& S, const std::vector<bool>& order_last,
                             cholmod_common& common) {
  const int nb = S.block_count();
  std::vector<bool> inner(nb);
  std::vector<int> inner_blocks, order;
  for (int b = 0; b < nb; ++b) {
    inner[b] = !order_last[b];
    if (inner[b]) inner_blocks.push_back(b);
  }
  BlockGraph graph = block_graph(S, inner);
  cholmod_sparse G = graph.header();
  std::vector<int> inner_order(inner_blocks.size());
  if (!inner_blocks.empty() &&
      !cholmod_metis(&G, nullptr, 0, /*postorder=*/1, inner_order.data(), &common))
    std::iota(inner_order.begin(), inner_order.end(), 0);
  order.reserve(nb);
  for (int k : inner_order) order.push_back(inner_blocks[k]);
  for (int b = 0; b < nb; ++b)
    if (order_last[b]) order.push_back(b);
  return order;
}

}  // namespace

const char* block_ordering_name(BlockOrderingMethod method) {
  return method == BlockOrderingMethod::minimum_degree ? "minimum degree (CAMD)"
                                                       : "nested dissection (METIS)";
}

std::vector<int> block_ordering(const BlockSparseMatrix& S, const std::vector<bool>& order_last,
                                BlockOrderingMethod method, cholmod_common& common) {
  return method == BlockOrderingMethod::minimum_degree ? camd_order(S, order_last, common)
                                                       : metis_order(S, order_last, common);
}

std::vector<int> scalar_permutation(const BlockSparseMatrix& S,
                                    const std::vector<int>& block_order) {
  std::vector<int> permutation;
  permutation.reserve(S.scalar_size());
  for (int b : block_order)
    for (int k = 0; k < S.block_size(b); ++k) permutation.push_back(S.block_start(b) + k);
  return permutation;
}

}  // namespace alidade::lsq
