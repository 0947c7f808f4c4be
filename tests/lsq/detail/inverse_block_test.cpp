// A block of S^-1 from solves restricted to the elimination tree above its
// indices (lsq/detail/inverse_block.hpp, LinearSolver::inverse_block)
// equals the same entries of S^-1 e_j from whole solves, on the factor of
// either numeric factorisation and of the dense solver, for indices spread
// over the tree (leaves, separators, the global block ordered last) and
// for a single index, on 1 to 3 threads.
#include "alidade/lsq/detail/inverse_block.hpp"
#include "alidade/lsq/detail/linear_solver.hpp"
#include "lsq/grid_system.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Core>

#include <vector>

using namespace alidade;

namespace {

// Every `stride`-th scalar index and the last three (the global block).
std::vector<int> spread_indices(int n, int stride) {
  std::vector<int> indices;
  for (int j = 1; j < n - 3; j += stride) indices.push_back(j);
  for (int j = n - 3; j < n; ++j) indices.push_back(j);
  return indices;
}

// The largest difference between the block and S^-1 e_j read at the indices.
double largest_error(const lsq::LinearSolver& solver, int n, const std::vector<int>& indices) {
  const Eigen::MatrixXd block = solver.inverse_block(indices);
  REQUIRE(block.rows() == static_cast<Eigen::Index>(indices.size()));
  REQUIRE(block.cols() == static_cast<Eigen::Index>(indices.size()));
  double error = 0;
  for (std::size_t b = 0; b < indices.size(); ++b) {
    Eigen::VectorXd x = Eigen::VectorXd::Unit(n, indices[b]);
    solver.solve(x);
    for (std::size_t a = 0; a < indices.size(); ++a)
      error = std::max(error,
                       std::abs(block(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)) -
                                x[indices[a]]));
  }
  return error;
}

}  // namespace

TEST_CASE("inverse block equals S^-1 e_j at its indices", "[lsq][inverse_block]") {
  const testing::Grid grid = testing::make_grid(30, 30, 6);
  const int n = grid.matrix.scalar_size();
  // More indices than one group of right-hand sides, so that several groups
  // are shared out to the threads.
  const std::vector<int> indices = spread_indices(n, 131);
  REQUIRE(indices.size() > 2 * lsq::kInverseBlockColumns);
  for (auto factorization : {lsq::Factorization::tree, lsq::Factorization::cholmod})
    for (int threads : {1, 2, 3}) {
      INFO(threads << " threads, "
                   << (factorization == lsq::Factorization::tree ? "tree-parallel" : "CHOLMOD's")
                   << " factorisation");
      auto solver = lsq::make_cholmod_solver(grid.matrix, grid.order_last, threads, factorization);
      REQUIRE(solver->factorize(grid.matrix));
      // S is diagonally dominant (condition number below ~3, entries of
      // S^-1 below ~0.1): both sides carry ~15 digits, and 1e-13 absolute
      // leaves room for the rounding of the solves' long sums, which run
      // in a different order (right-looking here, left-looking there).
      CHECK(largest_error(*solver, n, indices) < 1e-13);
      CHECK(largest_error(*solver, n, {n / 2}) < 1e-13);
    }
}

TEST_CASE("inverse block on a strip and by the dense solver", "[lsq][inverse_block]") {
  // A chain: every supernode's path to the root is long.
  const testing::Grid strip = testing::make_strip(300);
  const int n = strip.matrix.scalar_size();
  const std::vector<int> indices = spread_indices(n, 37);
  auto sparse =
      lsq::make_cholmod_solver(strip.matrix, strip.order_last, 2, lsq::Factorization::tree);
  REQUIRE(sparse->factorize(strip.matrix));
  CHECK(largest_error(*sparse, n, indices) < 1e-13);  // as above
  auto dense = lsq::make_dense_solver(strip.matrix);
  REQUIRE(dense->factorize(strip.matrix));
  CHECK(largest_error(*dense, n, indices) < 1e-13);
}
