// Dense Cholesky path for small systems: S is expanded to a dense matrix and
// factored by Eigen's LLT; its inverse is the full S^-1.
#include "alidade/lsq/detail/linear_solver.hpp"

#include <Eigen/Cholesky>

#include <stdexcept>
#include <string>

namespace alidade::lsq {
namespace {

class DenseInverse final : public SelectedInverse {
 public:
  explicit DenseInverse(Eigen::MatrixXd inverse) : inverse_(std::move(inverse)) {}
  double operator()(int i, int j) const override { return inverse_(i, j); }
  bool contains(int, int) const override { return true; }

 private:
  Eigen::MatrixXd inverse_;
};

class DenseSolver final : public LinearSolver {
 public:
  explicit DenseSolver(const BlockSparseMatrix& pattern) : n_(pattern.scalar_size()) {}

  bool factorize(const BlockSparseMatrix& S) override {
    Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(n_, n_);
    const auto& cp = S.column_pointers();
    const auto& ri = S.row_indices();
    const auto& x = S.values();
    for (int j = 0; j < n_; ++j)
      for (int k = cp[j]; k < cp[j + 1]; ++k)
        if (ri[k] <= j) dense(ri[k], j) = dense(j, ri[k]) = x[k];
    llt_.compute(dense);
    return llt_.info() == Eigen::Success;
  }

  void solve(Eigen::VectorXd& b) const override { b = llt_.solve(b); }

  std::vector<double> equilibrated_pivots(const BlockSparseMatrix& S) const override {
    std::vector<double> pivots(n_);
    const Eigen::MatrixXd& L = llt_.matrixLLT();
    for (int j = 0; j < n_; ++j) {
      const double s = S.coefficient(j, j);
      pivots[j] = s > 0 ? L(j, j) * L(j, j) / s : 0.0;
    }
    return pivots;
  }

  std::vector<int> factor_order() const override {
    std::vector<int> order(n_);
    for (int j = 0; j < n_; ++j) order[j] = j;
    return order;
  }

  Eigen::VectorXd null_vector(int factor_column) const override {
    Eigen::VectorXd e = Eigen::VectorXd::Unit(n_, factor_column);
    llt_.matrixU().solveInPlace(e);
    return e;
  }

  std::unique_ptr<SelectedInverse> selected_inverse() const override {
    return std::make_unique<DenseInverse>(llt_.solve(Eigen::MatrixXd::Identity(n_, n_)));
  }

  Eigen::MatrixXd inverse_block(const std::vector<int>& indices) const override {
    const auto n = static_cast<Eigen::Index>(indices.size());
    Eigen::MatrixXd unit = Eigen::MatrixXd::Zero(n_, n);
    for (Eigen::Index b = 0; b < n; ++b) unit(indices[b], b) = 1;
    const Eigen::MatrixXd columns = llt_.solve(unit);
    Eigen::MatrixXd out(n, n);
    for (Eigen::Index a = 0; a < n; ++a) out.row(a) = columns.row(indices[a]);
    return out;
  }

  std::string ordering_description() const override {
    return "natural order (dense), " + std::to_string(n_ * (n_ + 1) / 2) + " factor entries";
  }

 private:
  int n_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
};

}  // namespace

std::unique_ptr<LinearSolver> make_dense_solver(const BlockSparseMatrix& pattern) {
  return std::make_unique<DenseSolver>(pattern);
}

}  // namespace alidade::lsq
