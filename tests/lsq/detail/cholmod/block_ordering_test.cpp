// The two fill-reducing block orderings (minimum degree, nested dissection)
// are permutations that put the `order_last` blocks last; the sparse solver
// keeps the one with fewer factorisation flops (nested dissection on the
// two-dimensional neighbourhood of a large block, minimum degree on a
// strip) and solves the system to rounding under either, with either
// numeric factorisation (tree-parallel and CHOLMOD's).
#include "alidade/lsq/detail/cholmod/block_ordering.hpp"
#include "alidade/lsq/detail/cholmod/cholmod_header.hpp"
#include "alidade/lsq/detail/linear_solver.hpp"
#include "lsq/grid_system.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

using namespace alidade;
using testing::Grid;
using testing::make_grid;
using testing::make_strip;

namespace {

struct Analysed {
  std::vector<int> block_order;
  double flops = 0;
};

Analysed analyse(const Grid& grid, lsq::BlockOrderingMethod method) {
  cholmod_common common;
  cholmod_start(&common);
  common.print = 0;
  Analysed result;
  result.block_order = lsq::block_ordering(grid.matrix, grid.order_last, method, common);
  std::vector<int> permutation = lsq::scalar_permutation(grid.matrix, result.block_order);
  common.nmethods = 1;
  common.method[0].ordering = CHOLMOD_GIVEN;
  cholmod_sparse A = lsq::cholmod_header(grid.matrix);
  cholmod_factor* factor = cholmod_analyze_p(&A, permutation.data(), nullptr, 0, &common);
  REQUIRE(factor != nullptr);
  result.flops = common.fl;
  cholmod_free_factor(&factor, &common);
  cholmod_finish(&common);
  return result;
}

void require_solves(const Grid& grid, const lsq::LinearSolver& solver) {
  const int n = grid.matrix.scalar_size();
  Eigen::VectorXd x_true(n);
  for (int i = 0; i < n; ++i) x_true[i] = std::sin(0.37 * i) + 0.1 * (i % 5);
  Eigen::VectorXd x = grid.matrix.multiply(x_true);
  solver.solve(x);
  // Condition number below ~3 (diagonal dominance by a factor ~1.5 or more),
  // so the solution carries nearly all of double's digits; 1e-12 allows
  // for the rounding of ~n accumulations.
  CHECK((x - x_true).lpNorm<Eigen::Infinity>() < 1e-12);
}

}  // namespace

TEST_CASE("block orderings are permutations with the global blocks last", "[lsq][ordering]") {
  const Grid grid = make_grid(12, 15);
  for (auto method :
       {lsq::BlockOrderingMethod::minimum_degree, lsq::BlockOrderingMethod::nested_dissection}) {
    INFO(lsq::block_ordering_name(method));
    const Analysed a = analyse(grid, method);
    std::vector<int> sorted = a.block_order;
    std::sort(sorted.begin(), sorted.end());
    std::vector<int> identity(grid.matrix.block_count());
    std::iota(identity.begin(), identity.end(), 0);
    CHECK(sorted == identity);
    CHECK(a.block_order.back() == grid.matrix.block_count() - 1);
    const std::vector<int> scalars = lsq::scalar_permutation(grid.matrix, a.block_order);
    REQUIRE(static_cast<int>(scalars.size()) == grid.matrix.scalar_size());
    // Each block's scalars stay together and in order.
    for (size_t k = 0, s = 0; k < a.block_order.size(); ++k)
      for (int j = 0; j < grid.matrix.block_size(a.block_order[k]); ++j, ++s)
        CHECK(scalars[s] == grid.matrix.block_start(a.block_order[k]) + j);
  }
}

namespace {

// The ordering with fewer flops is `cheaper`, the solver names it, and the
// system solves under it.
void require_solver_keeps(const Grid& grid, lsq::BlockOrderingMethod cheaper) {
  const double md = analyse(grid, lsq::BlockOrderingMethod::minimum_degree).flops;
  const double nd = analyse(grid, lsq::BlockOrderingMethod::nested_dissection).flops;
  INFO("minimum degree " << md << " flops, nested dissection " << nd);
  REQUIRE((cheaper == lsq::BlockOrderingMethod::nested_dissection ? nd < md : md < nd));
  for (auto factorization : {lsq::Factorization::tree, lsq::Factorization::cholmod}) {
    auto solver = lsq::make_cholmod_solver(grid.matrix, grid.order_last, 2, factorization);
    CHECK(solver->ordering_description().rfind(lsq::block_ordering_name(cheaper), 0) == 0);
    REQUIRE(solver->factorize(grid.matrix));
    require_solves(grid, *solver);
  }
}

}  // namespace

TEST_CASE("the solver keeps nested dissection on a large two-dimensional block",
          "[lsq][ordering]") {
  require_solver_keeps(make_grid(60, 60), lsq::BlockOrderingMethod::nested_dissection);
}

TEST_CASE("the solver keeps minimum degree on a strip", "[lsq][ordering]") {
  require_solver_keeps(make_strip(400), lsq::BlockOrderingMethod::minimum_degree);
}
