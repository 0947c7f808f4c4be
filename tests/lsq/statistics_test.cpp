// Reliability from the sparse cofactor blocks equals a dense reference
// computation Q_vv = Q_ll - A Q_xx A^T with Q_xx a dense inverse, and the
// redundancy numbers add up to the redundancy; a rejected observation's
// tests are those of its prediction, against a dense re-adjustment without it.
#include "alidade/lsq/statistics.hpp"
#include "alidade/lsq/adjustment.hpp"
#include "lsq/pinhole_bundle.hpp"

#include <Eigen/Cholesky>
#include <catch2/catch.hpp>

using namespace alidade;

namespace {

struct DenseReference {
  Eigen::MatrixXd A;    // unwhitened Jacobian, observations x parameters
  Eigen::MatrixXd Qll;  // a priori cofactors (block diagonal)
  Eigen::VectorXd v;    // residuals
  Eigen::MatrixXd Qxx;
  Eigen::MatrixXd N;         // A^T P A over the active observations, plus the priors
  Eigen::VectorXd gradient;  // A^T P v over the active observations, plus the priors
  std::vector<bool> active;  // per row: of an active observation (in N)
};

DenseReference dense_reference(const lsq::Problem& problem) {
  const auto n = problem.parameter_count();
  Eigen::Index rows = 0;  // the components of every observation, active or not
  for (lsq::ObservationId i = 0; i < problem.observation_count(); ++i)
    rows += problem.residual_size(i);
  DenseReference ref;
  ref.A = Eigen::MatrixXd::Zero(rows, n);
  ref.Qll = Eigen::MatrixXd::Zero(rows, rows);
  ref.v = Eigen::VectorXd::Zero(rows);
  Eigen::Index row = 0;
  for (lsq::ObservationId i = 0; i < problem.observation_count(); ++i) {
    const auto blocks = problem.observation_blocks(i);
    const int m = problem.residual_size(i);
    std::vector<std::vector<double>> storage(blocks.size());
    std::vector<double*> jac(blocks.size());
    for (size_t k = 0; k < blocks.size(); ++k) {
      storage[k].resize(m * problem.block_size(blocks[k]));
      jac[k] = storage[k].data();
    }
    Eigen::VectorXd r(m);
    REQUIRE(problem.evaluate(i, r.data(), jac.data()));
    for (size_t k = 0; k < blocks.size(); ++k)
      for (int a = 0; a < m; ++a)
        for (int c = 0; c < problem.block_size(blocks[k]); ++c)
          ref.A(row + a, problem.offset(blocks[k]) + c) +=
              storage[k][a * problem.block_size(blocks[k]) + c];
    ref.Qll.block(row, row, m, m) = problem.covariance(i);
    ref.v.segment(row, m) = r;
    ref.active.insert(ref.active.end(), m, problem.observation(i).active);
    row += m;
  }
  // N from the active observations only (a rejected one is not in the adjustment).
  Eigen::MatrixXd Aobs = ref.A.topRows(row);
  for (Eigen::Index k = 0; k < row; ++k)
    if (!ref.active[k]) Aobs.row(k).setZero();
  const Eigen::MatrixXd P = ref.Qll.topLeftCorner(row, row).inverse();
  Eigen::MatrixXd& N = ref.N;
  N = Aobs.transpose() * P * Aobs;
  ref.gradient = Aobs.transpose() * (P * ref.v.head(row));
  for (lsq::BlockId b = 0; b < problem.block_count(); ++b)
    for (int c = 0; c < problem.block_size(b); ++c)
      if (problem.state(b, c) == lsq::ComponentState::weighted) {
        const double s = problem.prior_sigma(b, c);
        const auto j = problem.offset(b) + c;
        N(j, j) += 1.0 / (s * s);
        ref.gradient[j] += (problem.values(b)[c] - problem.prior_value(b, c)) / (s * s);
      }
  ref.Qxx = N.ldlt().solve(Eigen::MatrixXd::Identity(n, n));
  ref.A.conservativeResize(row, n);
  ref.Qll.conservativeResize(row, row);
  ref.v.conservativeResize(row);
  return ref;
}

}  // namespace

TEST_CASE("reliability equals the dense reference", "[lsq][statistics]") {
  auto bundle = testing::make_pinhole_bundle({});
  lsq::Adjustment adjustment(bundle.problem, {});
  const auto summary = adjustment.solve();
  REQUIRE(summary.converged());
  const lsq::TestSettings settings;
  const auto reliability =
      lsq::compute_reliability(bundle.problem, adjustment.covariance(), summary.sigma0, settings);
  const auto ref = dense_reference(bundle.problem);
  const Eigen::MatrixXd Qvv = ref.Qll - ref.A * ref.Qxx * ref.A.transpose();
  const Eigen::MatrixXd P = ref.Qll.inverse();
  const Eigen::MatrixXd QvvP = Qvv * P;
  const Eigen::MatrixXd PQvvP = P * Qvv * P;
  const Eigen::VectorXd Pv = P * ref.v;
  const double delta0 = settings.delta0();
  // Both sides are double-precision eliminations of a system with condition
  // ~1e6; 1e-9 absolute on O(1) quantities (r, w, delta0-scaled) holds with margin.
  for (Eigen::Index k = 0; k < ref.v.size(); ++k) {
    CHECK(reliability.redundancy[k] == Approx(QvvP(k, k)).margin(1e-9));
    CHECK(reliability.w[k] == Approx(Pv[k] / std::sqrt(PQvvP(k, k))).margin(1e-9));
    const double sigma = std::sqrt(ref.Qll(k, k));
    CHECK(reliability.mdb[k] / sigma ==
          Approx(delta0 / std::sqrt(PQvvP(k, k)) / sigma).margin(1e-9));
    CHECK(reliability.external[k] ==
          Approx(delta0 * std::sqrt(P(k, k) / PQvvP(k, k) - 1)).margin(1e-9));
    CHECK(reliability.gross_error[k] / sigma == Approx(-Pv[k] / PQvvP(k, k) / sigma).margin(1e-9));
  }
  // The redundancy numbers of observations and priors add up to the redundancy.
  CHECK(reliability.total_redundancy() ==
        Approx(static_cast<double>(summary.redundancy)).margin(1e-6));
}

TEST_CASE("group statistics split v^T P v and the redundancy", "[lsq][statistics]") {
  auto bundle = testing::make_pinhole_bundle({});
  lsq::Adjustment adjustment(bundle.problem, {});
  const auto summary = adjustment.solve();
  REQUIRE(summary.converged());
  const auto reliability =
      lsq::compute_reliability(bundle.problem, adjustment.covariance(), summary.sigma0, {});
  const auto groups = lsq::group_statistics(bundle.problem, reliability);
  REQUIRE(groups.size() == 1);
  const double prior_share = reliability.total_redundancy() - groups[0].redundancy;
  CHECK(prior_share >= 0.0);
  CHECK(groups[0].vtpv <= summary.final_vtpv * (1 + 1e-12));
  CHECK(groups[0].estimated_factor == Approx(groups[0].vtpv / groups[0].redundancy));
}

TEST_CASE("global test and F-test", "[lsq][statistics]") {
  const auto test = lsq::global_test(100.0, 100.0, 0.05);
  CHECK(test.passed);
  CHECK(test.statistic == Approx(1.0));
  CHECK(test.lower == Approx(74.2219 / 100).epsilon(1e-4));
  CHECK(test.upper == Approx(129.561 / 100).epsilon(1e-4));
  CHECK_FALSE(lsq::global_test(150.0, 100.0, 0.05).passed);

  // One parameter of 3 sigma with 20 degrees of freedom: t = 3 > t(0.975, 20) = 2.086.
  Eigen::MatrixXd H(1, 2);
  H << 1, 0;
  Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(2, 2) * 4.0;
  const auto t =
      lsq::f_test(H, Eigen::VectorXd::Zero(1), Eigen::Vector2d(6.0, 0.0), Q, 1.0, 20, 0.05);
  CHECK(t.statistic == Approx(9.0));
  CHECK(t.critical == Approx(2.08596 * 2.08596).epsilon(1e-4));
  CHECK(t.rejected);
}

TEST_CASE("a rejected image observation is tested as a prediction", "[lsq][statistics]") {
  auto bundle = testing::make_pinhole_bundle({});
  // A rejected observation stays out of the adjustment; its cofactor blocks
  // must still be available so that it is tested as a prediction.
  const lsq::ObservationId rejected = 5;
  bundle.problem.set_active(rejected, false);
  lsq::Adjustment adjustment(bundle.problem, {});
  const auto summary = adjustment.solve();
  REQUIRE(summary.converged());
  const auto covariance = adjustment.covariance();
  for (auto a : bundle.problem.observation_blocks(rejected))
    for (auto b : bundle.problem.observation_blocks(rejected)) CHECK(covariance.has_cofactor(a, b));
  const auto reliability = lsq::compute_reliability(bundle.problem, covariance, summary.sigma0, {});
  const auto k = reliability.first[rejected];
  CHECK(reliability.redundancy[k] == 0.0);
  // A prediction's residual cofactor is Q_ll + A Q_xx A^T: larger than its sigma.
  CHECK(reliability.sigma_v[k] > 0.5);      // the image sigma of the bundle is 0.5
  CHECK(std::abs(reliability.w[k]) < 5.0);  // noise only: |w| within a few units
}

namespace {

// Dense Gauss-Newton on the active observations and the priors of `problem`,
// from its current values until the corrections vanish: the re-adjustment
// without the inactive observations, independent of the engine's sparse
// path. Returns the dense Q_xx at the solution.
Eigen::MatrixXd dense_readjustment(lsq::Problem& problem) {
  for (int iteration = 0; iteration < 50; ++iteration) {
    const auto ref = dense_reference(problem);
    const Eigen::VectorXd dx = -ref.N.ldlt().solve(ref.gradient);
    problem.all_values() += dx;
    if (std::sqrt(dx.dot(ref.N * dx)) < 1e-12) break;  // in sigmas: far below 1e-9
  }
  return dense_reference(problem).Qxx;
}

}  // namespace

TEST_CASE("a rejected observation is tested by its prediction: MDB delta0 sigma_pred",
          "[lsq][statistics]") {
  // The engine's adjustment without observation 5 against a dense
  // re-adjustment without it from the same start: the predicted residual
  // v = f(x^) - l, sigma_pred = sqrt(Q_ll + A Q_xx A^T), the MDB delta0
  // sigma_pred, the estimated error -v, w = v / sigma_pred, no external
  // reliability.
  const lsq::ObservationId rejected = 5;
  auto bundle = testing::make_pinhole_bundle({});
  auto dense = testing::make_pinhole_bundle({});
  bundle.problem.set_active(rejected, false);
  dense.problem.set_active(rejected, false);
  lsq::SolverOptions options;
  options.correction_tolerance = 1e-10;  // the engine's solution to 1e-10 sigma
  lsq::Adjustment adjustment(bundle.problem, options);
  const auto summary = adjustment.solve();
  REQUIRE(summary.converged());
  const lsq::TestSettings settings;
  const auto reliability =
      lsq::compute_reliability(bundle.problem, adjustment.covariance(), summary.sigma0, settings);

  const Eigen::MatrixXd Qxx = dense_readjustment(dense.problem);
  const auto ref = dense_reference(dense.problem);
  const Eigen::Index row = reliability.first[rejected];  // both number rows alike
  for (int c = 0; c < dense.problem.residual_size(rejected); ++c) {
    const auto k = row + c;
    REQUIRE_FALSE(ref.active[k]);
    const double v = ref.v[k];
    const double sigma_pred =
        std::sqrt(ref.Qll(k, k) + ref.A.row(k) * Qxx * ref.A.row(k).transpose());
    const double sigma = std::sqrt(ref.Qll(k, k));
    CHECK(sigma_pred > sigma);
    // Two solutions of the same problem, each to 1e-10 of its sigmas, and
    // the same cofactors from a sparse and a dense inverse (condition
    // ~1e6): 1e-9 of the observation's sigma.
    CHECK(reliability.residual[k] / sigma == Approx(v / sigma).margin(1e-9));
    CHECK(reliability.sigma_v[k] / sigma == Approx(sigma_pred / sigma).margin(1e-9));
    CHECK(reliability.mdb[k] / sigma ==
          Approx(settings.delta0() * sigma_pred / sigma).margin(1e-9));
    CHECK(reliability.gross_error[k] / sigma == Approx(-v / sigma).margin(1e-9));
    CHECK(reliability.w[k] == Approx(v / sigma_pred).margin(1e-9));
    CHECK(reliability.external[k] == 0.0);
    // The in-adjustment formula would give delta0 sigma^2 / sigma_pred, below delta0 sigma.
    CHECK(reliability.mdb[k] > settings.delta0() * sigma);
  }
}
