// The supernodal Takahashi recurrences (lsq/detail/selected_inverse.cpp) reproduce
// S^-1 on the whole factor pattern: checked column by column against
// S^-1 e_j from the factorisation, on the factor of either numeric
// factorisation (tree-parallel and CHOLMOD's), on 1 to 3 threads, on a grid
// system whose tree levels hold many supernodes for the threads to share and
// on a strip (a chain: one supernode per level of the elimination tree).
#include "alidade/lsq/detail/linear_solver.hpp"
#include "lsq/grid_system.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Core>

using namespace alidade;

namespace {

// Compares every entry of columns j (stride apart) of the selected inverse
// with the solution of S x = e_j. Returns the number of entries compared.
long compare_columns(const testing::Grid& grid, int stride, int threads,
                     lsq::Factorization factorization) {
  auto solver = lsq::make_cholmod_solver(grid.matrix, grid.order_last, threads, factorization);
  REQUIRE(solver->factorize(grid.matrix));
  const auto inverse = solver->selected_inverse();
  const int n = grid.matrix.scalar_size();
  long compared = 0;
  double largest_error = 0;
  for (int j = 0; j < n; j += stride) {
    Eigen::VectorXd x = Eigen::VectorXd::Unit(n, j);
    solver->solve(x);
    for (int i = 0; i < n; ++i) {
      if (!inverse->contains(i, j)) continue;
      largest_error = std::max(largest_error, std::abs((*inverse)(i, j) - x[i]));
      ++compared;
    }
    // The diagonal and the pattern of S itself are always on the factor's.
    CHECK(inverse->contains(j, j));
  }
  // S is diagonally dominant (condition number below ~3, entries of S^-1
  // below ~0.1): both sides carry ~15 digits, and 1e-13 absolute leaves
  // room for the rounding of the recurrences' long sums.
  CHECK(largest_error < 1e-13);
  return compared;
}

}  // namespace

TEST_CASE("selected inverse equals S^-1 e_j on a large grid system", "[lsq][selected]") {
  // Blocks of 6 as a photo's; over 200000 factor entries, so the threads
  // share the supernodes of each level.
  const testing::Grid grid = testing::make_grid(40, 40, 6);
  for (auto factorization : {lsq::Factorization::tree, lsq::Factorization::cholmod})
    for (int threads : {1, 2, 3}) {
      INFO(threads << " threads, "
                   << (factorization == lsq::Factorization::tree ? "tree-parallel" : "CHOLMOD's")
                   << " factorisation");
      const long compared = compare_columns(grid, 97, threads, factorization);
      INFO(compared << " entries compared");
      CHECK(compared > 10000);  // far more than the diagonal: the fill is checked too
    }
}

TEST_CASE("selected inverse equals S^-1 e_j on a strip", "[lsq][selected]") {
  const testing::Grid grid = testing::make_strip(300);
  for (auto factorization : {lsq::Factorization::tree, lsq::Factorization::cholmod})
    for (int threads : {1, 2}) CHECK(compare_columns(grid, 7, threads, factorization) > 0);
}
