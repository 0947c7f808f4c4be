// The selected-inverse cofactors (Takahashi on the reduced system plus point
// back-substitution) equal a dense inverse of the full normal matrix, on
// every path and with either sparse factorisation.
#include "alidade/lsq/covariance.hpp"
#include "alidade/lsq/adjustment.hpp"
#include "lsq/pinhole_bundle.hpp"

#include <Eigen/Cholesky>
#include <catch2/catch.hpp>

using namespace alidade;

namespace {

// Dense N = A^T P A + priors at the current values, built from the model
// Jacobians directly: the reference the engine must reproduce.
Eigen::MatrixXd dense_normal_matrix(const lsq::Problem& problem) {
  const auto n = problem.parameter_count();
  Eigen::MatrixXd N = Eigen::MatrixXd::Zero(n, n);
  for (lsq::ObservationId i = 0; i < problem.observation_count(); ++i) {
    const auto blocks = problem.observation_blocks(i);
    const int m = problem.residual_size(i);
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(m, n);
    std::vector<std::vector<double>> storage(blocks.size());
    std::vector<double*> jac(blocks.size());
    for (size_t k = 0; k < blocks.size(); ++k) {
      storage[k].resize(m * problem.block_size(blocks[k]));
      jac[k] = storage[k].data();
    }
    std::vector<double> r(m);
    REQUIRE(problem.evaluate(i, r.data(), jac.data()));
    for (size_t k = 0; k < blocks.size(); ++k)
      for (int row = 0; row < m; ++row)
        for (int c = 0; c < problem.block_size(blocks[k]); ++c)
          A(row, problem.offset(blocks[k]) + c) +=
              storage[k][row * problem.block_size(blocks[k]) + c];
    const Eigen::MatrixXd WA = problem.whitening(i) * A;
    N += WA.transpose() * WA;
  }
  for (lsq::BlockId b = 0; b < problem.block_count(); ++b)
    for (int c = 0; c < problem.block_size(b); ++c)
      if (problem.state(b, c) == lsq::ComponentState::weighted) {
        const double s = problem.prior_sigma(b, c);
        N(problem.offset(b) + c, problem.offset(b) + c) += 1.0 / (s * s);
      }
  return N;
}

}  // namespace

TEST_CASE("selected-inverse cofactors equal the dense inverse", "[lsq][covariance]") {
  struct Path {
    const char* name;
    lsq::LinearSolverType type;
    lsq::Factorization factorization;
  };
  for (const Path path :
       {Path{"Schur, tree-parallel", lsq::LinearSolverType::sparse_schur, lsq::Factorization::tree},
        Path{"Schur, CHOLMOD", lsq::LinearSolverType::sparse_schur, lsq::Factorization::cholmod},
        Path{"plain, tree-parallel", lsq::LinearSolverType::sparse_plain, lsq::Factorization::tree},
        Path{"plain, CHOLMOD", lsq::LinearSolverType::sparse_plain, lsq::Factorization::cholmod},
        Path{"dense", lsq::LinearSolverType::dense, lsq::Factorization::tree}}) {
    INFO(path.name);
    auto bundle = testing::make_pinhole_bundle({});
    lsq::SolverOptions options;
    options.linear_solver = path.type;
    options.factorization = path.factorization;
    lsq::Adjustment adjustment(bundle.problem, options);
    REQUIRE(adjustment.solve().converged());
    const auto covariance = adjustment.covariance();
    const Eigen::MatrixXd N = dense_normal_matrix(bundle.problem);
    const Eigen::MatrixXd Q = N.ldlt().solve(Eigen::MatrixXd::Identity(N.rows(), N.cols()));
    const auto& problem = bundle.problem;
    int compared = 0;
    for (lsq::ObservationId i = 0; i < problem.observation_count(); ++i) {
      const auto blocks = problem.observation_blocks(i);
      for (auto a : blocks)
        for (auto b : blocks) {
          REQUIRE(covariance.has_cofactor(a, b));
          const Eigen::MatrixXd engine = covariance.cofactor(a, b);
          const Eigen::MatrixXd reference = Q.block(problem.offset(a), problem.offset(b),
                                                    problem.block_size(a), problem.block_size(b));
          // Both are inverses of the same matrix computed in double precision by
          // different eliminations; N's condition (~1e6 here) leaves > 1e-10 agreement.
          const double scale =
              std::sqrt(Q.diagonal().segment(problem.offset(a), problem.block_size(a)).maxCoeff() *
                        Q.diagonal().segment(problem.offset(b), problem.block_size(b)).maxCoeff());
          CHECK((engine - reference).cwiseAbs().maxCoeff() <= 1e-10 * scale);
          ++compared;
        }
    }
    CHECK(compared > 100);
  }
}

TEST_CASE("cofactors of fixed components are zero", "[lsq][covariance]") {
  auto bundle = testing::make_pinhole_bundle({});
  bundle.problem.set_component_state(bundle.cameras[0], 5, lsq::ComponentState::fixed);
  const double kappa_before = bundle.problem.values(bundle.cameras[0])[5];
  lsq::Adjustment adjustment(bundle.problem, {});
  REQUIRE(adjustment.solve().converged());
  const auto covariance = adjustment.covariance();
  const Eigen::MatrixXd Q = covariance.cofactor(bundle.cameras[0], bundle.cameras[0]);
  CHECK(Q.row(5).cwiseAbs().maxCoeff() == 0.0);
  CHECK(Q(0, 0) > 0.0);
  CHECK(bundle.problem.values(bundle.cameras[0])[5] == kappa_before);
}
