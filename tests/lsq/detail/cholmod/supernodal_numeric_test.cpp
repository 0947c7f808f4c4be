// The tree-parallel supernodal factorisation (lsq/detail/cholmod/supernodal_numeric.cpp)
// on CHOLMOD's symbolic analysis gives CHOLMOD's own numeric factor, entry
// by entry, on 1 to 4 threads, on a grid system large enough that the
// threads share its top supernodes and the Cholesky of its root; it repeats
// itself bit for bit; and it reports a matrix that is not positive definite
// wherever the failing pivot lies (any panel of the root included), then
// factors a good one again; its triangular solves give CHOLMOD's solution.
#include "alidade/lsq/detail/cholmod/supernodal_numeric.hpp"
#include "alidade/lsq/detail/cholmod/cholmod_header.hpp"
#include "lsq/grid_system.hpp"

#include <catch2/catch.hpp>

#include <cholmod.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

using namespace alidade;

namespace {

class CholmodSession {
 public:
  CholmodSession() {
    cholmod_start(&common_);
    common_.supernodal = CHOLMOD_SUPERNODAL;
    common_.final_ll = 1;
    common_.quick_return_if_not_posdef = 1;
    common_.print = 0;
  }
  ~CholmodSession() {
    cholmod_free_factor(&reference_, &common_);
    cholmod_free_factor(&ours_, &common_);
    cholmod_finish(&common_);
  }

  // CHOLMOD's analysis (its own ordering), factored by CHOLMOD, and a copy
  // of the symbolic factor with room for values, for SupernodalNumeric.
  void analyse_and_factor(const lsq::BlockSparseMatrix& S) {
    cholmod_sparse A = lsq::cholmod_header(S);
    reference_ = cholmod_analyze(&A, &common_);
    REQUIRE(reference_ != nullptr);
    ours_ = cholmod_copy_factor(reference_, &common_);
    REQUIRE(cholmod_change_factor(CHOLMOD_REAL, 1, 1, 1, 1, ours_, &common_));
    REQUIRE(cholmod_factorize(&A, reference_, &common_));
    REQUIRE(reference_->minor == reference_->n);
  }

  const cholmod_factor& symbolic() const { return *ours_; }
  double* values() { return static_cast<double*>(ours_->x); }

  // Largest difference between the two factors on the lower triangle of
  // every supernode, relative to the largest entry of CHOLMOD's.
  double relative_difference() const {
    const int* super = static_cast<const int*>(reference_->super);
    const int* pi = static_cast<const int*>(reference_->pi);
    const int* px = static_cast<const int*>(reference_->px);
    const double* a = static_cast<const double*>(reference_->x);
    const double* b = static_cast<const double*>(ours_->x);
    double largest = 0, difference = 0;
    for (size_t s = 0; s < reference_->nsuper; ++s) {
      const int rows = pi[s + 1] - pi[s], columns = super[s + 1] - super[s];
      for (int j = 0; j < columns; ++j)
        for (int r = j; r < rows; ++r) {
          const long k = px[s] + static_cast<long>(j) * rows + r;
          largest = std::max(largest, std::abs(a[k]));
          difference = std::max(difference, std::abs(a[k] - b[k]));
        }
    }
    return difference / largest;
  }

  const int* permutation() const { return static_cast<const int*>(ours_->Perm); }

  // S^-1 b by CHOLMOD's own solve with its own factor.
  Eigen::VectorXd reference_solution(const Eigen::VectorXd& b) {
    cholmod_dense B{};
    B.nrow = B.nzmax = B.d = static_cast<size_t>(b.size());
    B.ncol = 1;
    B.x = const_cast<double*>(b.data());
    B.xtype = CHOLMOD_REAL;
    B.dtype = CHOLMOD_DOUBLE;
    cholmod_dense* x = cholmod_solve(CHOLMOD_A, reference_, &B, &common_);
    REQUIRE(x != nullptr);
    Eigen::VectorXd out = Eigen::Map<const Eigen::VectorXd>(static_cast<double*>(x->x), b.size());
    cholmod_free_dense(&x, &common_);
    return out;
  }

  std::vector<double> our_values() const {
    const double* b = static_cast<const double*>(ours_->x);
    return std::vector<double>(b, b + ours_->xsize);
  }

 private:
  cholmod_common common_{};
  cholmod_factor* reference_ = nullptr;
  cholmod_factor* ours_ = nullptr;
};

// With S's diagonal entry of scalar column `failing` made negative the
// factorisation fails; with it restored it succeeds and equals CHOLMOD's
// factor again (as in the first test, to 1e-13).
void check_failing_pivot(lsq::SupernodalNumeric& numeric, lsq::BlockSparseMatrix& S,
                         CholmodSession& cholmod, int failing) {
  int block = 0;
  while (S.block_start(block) + S.block_size(block) <= failing) ++block;
  const int local = failing - S.block_start(block);
  double& diagonal = S.block(block, block)(local, local);
  const double saved = diagonal;
  diagonal = -1;
  CHECK_FALSE(numeric.factorize(S, cholmod.values()));
  diagonal = saved;
  REQUIRE(numeric.factorize(S, cholmod.values()));
  CHECK(cholmod.relative_difference() < 1e-13);
}

}  // namespace

TEST_CASE("supernodal numeric factor equals CHOLMOD's on 1 to 4 threads", "[lsq][supernodal]") {
  const testing::Grid grid = testing::make_grid(40, 40, 6);
  CholmodSession cholmod;
  cholmod.analyse_and_factor(grid.matrix);
  for (int threads = 1; threads <= 4; ++threads) {
    lsq::SupernodalNumeric numeric(cholmod.symbolic(), grid.matrix, threads);
    INFO(threads << " threads, " << numeric.top_share() << " of the flops above the cut");
    if (threads > 1) {
      CHECK(numeric.top_share() > 0);
      CHECK(numeric.shared_supernodes() > 0);  // the shared path is exercised
      CHECK(numeric.shared_diagonals() > 0);   // and so is the shared Cholesky of the root
    }
    REQUIRE(numeric.factorize(grid.matrix, cholmod.values()));
    // S is diagonally dominant (condition number below ~3, entries of L of
    // order 1 to 3); the factors differ only in the order of the update sums
    // (up to ~500 terms per entry), a few hundred ulps at most.
    CHECK(cholmod.relative_difference() < 1e-13);
  }
}

TEST_CASE("supernodal numeric factor repeats itself bit for bit", "[lsq][supernodal]") {
  const testing::Grid grid = testing::make_grid(40, 40, 6);
  CholmodSession cholmod;
  cholmod.analyse_and_factor(grid.matrix);
  lsq::SupernodalNumeric numeric(cholmod.symbolic(), grid.matrix, 2);
  REQUIRE(numeric.factorize(grid.matrix, cholmod.values()));
  const std::vector<double> first = cholmod.our_values();
  for (int repeat = 0; repeat < 5; ++repeat) {
    REQUIRE(numeric.factorize(grid.matrix, cholmod.values()));
    CHECK(cholmod.our_values() == first);
  }
}

TEST_CASE("supernodal numeric factorisation reports a matrix that is not positive definite",
          "[lsq][supernodal]") {
  // A grid whose supernodes above the cut are shared by the threads, and a
  // small one whose supernodes above the cut are all light (thread 0 alone).
  for (const auto& [rows, shared_top] : {std::pair{40, true}, std::pair{12, false}}) {
    testing::Grid grid = testing::make_grid(rows, rows, 6);
    CholmodSession cholmod;
    cholmod.analyse_and_factor(grid.matrix);
    lsq::BlockSparseMatrix& S = grid.matrix;
    const int n = S.scalar_size();
    // Failing pivots all over the tree: leaves, the supernodes above the
    // cut, the global block last (tests/lsq/solver_paths_test.cpp checks
    // that all threads stop together, on more threads than cores).
    for (int threads : {1, 3}) {
      lsq::SupernodalNumeric numeric(cholmod.symbolic(), S, threads);
      if (threads > 1) {
        REQUIRE(numeric.top_share() > 0);
        CHECK((numeric.shared_supernodes() > 0) == shared_top);
      }
      for (int repeat = 0; repeat < 2; ++repeat)
        for (int column = 0; column < n; column += std::max(1, n / 8)) {
          const int failing = repeat == 1 ? n - 1 - column : column;
          INFO(rows << " x " << rows << " grid, " << threads << " threads, column " << failing);
          check_failing_pivot(numeric, S, cholmod, failing);
        }
    }
  }
}

TEST_CASE("the threads' shared Cholesky of the root supernode reports a failing pivot in any panel",
          "[lsq][supernodal]") {
  // The root supernode of the 40 x 40 grid has more than two panels' worth of
  // columns, so the team factors its diagonal block panel by panel; a pivot
  // made negative in its first panel, in a later one or in its last column
  // fails the factorisation on every thread, and the next one succeeds.
  testing::Grid grid = testing::make_grid(40, 40, 6);
  CholmodSession cholmod;
  cholmod.analyse_and_factor(grid.matrix);
  lsq::BlockSparseMatrix& S = grid.matrix;
  const cholmod_factor& symbolic = cholmod.symbolic();
  const int* super = static_cast<const int*>(symbolic.super);
  const int root_first = super[symbolic.nsuper - 1], root_columns = S.scalar_size() - root_first;
  REQUIRE(root_columns > 2 * 128 + 1);
  for (int threads : {2, 3}) {
    lsq::SupernodalNumeric numeric(cholmod.symbolic(), S, threads);
    REQUIRE(numeric.shared_diagonals() > 0);
    for (int offset : {0, 130, root_columns / 2 + 1, root_columns - 1}) {
      INFO(threads << " threads, root column " << offset << " of " << root_columns);
      check_failing_pivot(numeric, S, cholmod, cholmod.permutation()[root_first + offset]);
    }
  }
}

TEST_CASE("supernodal solve equals CHOLMOD's on 1 to 4 threads", "[lsq][supernodal]") {
  const testing::Grid grid = testing::make_grid(40, 40, 6);
  CholmodSession cholmod;
  cholmod.analyse_and_factor(grid.matrix);
  const int n = grid.matrix.scalar_size();
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) b[i] = std::cos(0.41 * i) - 0.2;
  for (int threads = 1; threads <= 4; ++threads) {
    INFO(threads << " threads");
    lsq::SupernodalNumeric numeric(cholmod.symbolic(), grid.matrix, threads);
    REQUIRE(numeric.factorize(grid.matrix, cholmod.values()));
    Eigen::VectorXd x = b;
    numeric.solve(cholmod.values(), cholmod.permutation(), x.data());
    // S x = b: S is well conditioned (below ~3), so the residual bounds the
    // error; rounding of the sums leaves ~1e-15 relative.
    CHECK((grid.matrix.multiply(x) - b).norm() <= 1e-13 * b.norm());
    CHECK((x - cholmod.reference_solution(b)).norm() <= 1e-13 * x.norm());
  }
}
