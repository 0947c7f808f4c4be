// The three linear-solver paths (Schur complement and sparse Cholesky of the
// reduced system, sparse Cholesky of the full normal matrix, dense Cholesky)
// solve the same synthetic bundle to the same estimates and sigma0, each
// sparse path with either numeric factorisation (the tree-parallel one and
// CHOLMOD's), the Schur path with chord steps (the previous factor reused
// after a step below one sigma); a datum-free bundle is rejected with the
// undetermined parameters named, by every path and factorisation.
#include "alidade/lsq/adjustment.hpp"
#include "alidade/lsq/solver.hpp"
#include "lsq/pinhole_bundle.hpp"

#include <catch2/catch.hpp>

#include <string>

using namespace alidade;

namespace {

constexpr lsq::Factorization kFactorizations[] = {lsq::Factorization::tree,
                                                  lsq::Factorization::cholmod};

const char* factorization_name(lsq::Factorization factorization) {
  return factorization == lsq::Factorization::tree ? "tree-parallel" : "CHOLMOD's";
}

struct Solved {
  Eigen::VectorXd values;
  lsq::SolverSummary summary;
};

Solved solve_with(lsq::LinearSolverType path, lsq::Factorization factorization, int threads = 0) {
  auto bundle = testing::make_pinhole_bundle({});
  lsq::SolverOptions options;
  options.linear_solver = path;
  options.factorization = factorization;
  options.threads = threads;
  // Every correction below 1e-7 of its sigma (~1e-2 here) leaves the paths
  // within ~1e-9 of each other, far inside the 1e-9 relative check below.
  options.correction_tolerance = 1e-7;
  options.cost_tolerance = 1e-12;
  options.max_iterations = 50;
  auto summary = lsq::solve(bundle.problem, options);
  return {bundle.problem.all_values(), summary};
}

// All paths iterate to the same fixed point, where the gradient vanishes;
// they differ only by rounding in the linear algebra, far below 1e-9.
void check_same_estimates(const Solved& a, const Solved& b) {
  const double scale = a.values.cwiseAbs().maxCoeff();
  CHECK((a.values - b.values).cwiseAbs().maxCoeff() <= 1e-9 * scale);
  CHECK(a.summary.sigma0 == Approx(b.summary.sigma0).epsilon(1e-9));
}

// The Schur path's confirming step solves with the factor of the step
// before it; a chord step follows only an accepted undamped factored step
// below one sigma.
void check_chord_steps(const lsq::SolverSummary& summary) {
  const auto& log = summary.log;
  CHECK(log.back().reused_factorization);
  for (std::size_t k = 0; k < log.size(); ++k) {
    if (!log[k].reused_factorization) continue;
    INFO("iteration " << log[k].iteration);
    CHECK(log[k].lambda == 0);
    REQUIRE(k > 0);
    CHECK_FALSE(log[k - 1].reused_factorization);
    CHECK(log[k - 1].accepted);
    CHECK(log[k - 1].lambda == 0);
    CHECK(log[k - 1].max_correction_ratio < 1);
  }
}

}  // namespace

TEST_CASE("Schur, plain sparse and dense paths agree with either sparse factorisation",
          "[lsq][solver]") {
  // The dense path (Eigen's Cholesky of the whole normal matrix) is the
  // reference: no elimination, no ordering, no supernodes.
  const Solved dense = solve_with(lsq::LinearSolverType::dense, lsq::Factorization::tree);
  REQUIRE(dense.summary.converged());
  CHECK(dense.summary.linear_solver == lsq::LinearSolverType::dense);
  for (const auto& it : dense.summary.log) CHECK_FALSE(it.reused_factorization);
  // The noise is 1 sigma, so sigma0 must be near 1 (redundancy ~ 500: +-0.1 is > 3 sd).
  CHECK(dense.summary.sigma0 == Approx(1.0).margin(0.1));
  for (const lsq::Factorization factorization : kFactorizations) {
    INFO(factorization_name(factorization) << " factorisation");
    const Solved schur = solve_with(lsq::LinearSolverType::sparse_schur, factorization);
    const Solved plain = solve_with(lsq::LinearSolverType::sparse_plain, factorization);
    REQUIRE(schur.summary.converged());
    REQUIRE(plain.summary.converged());
    CHECK(schur.summary.linear_solver == lsq::LinearSolverType::sparse_schur);
    CHECK(plain.summary.linear_solver == lsq::LinearSolverType::sparse_plain);
    check_same_estimates(schur, dense);
    check_same_estimates(plain, dense);
    check_chord_steps(schur.summary);
    for (const auto& it : plain.summary.log) CHECK_FALSE(it.reused_factorization);
  }
}

TEST_CASE("the tree-parallel and CHOLMOD's factorisations give the same estimates",
          "[lsq][solver]") {
  for (auto path : {lsq::LinearSolverType::sparse_schur, lsq::LinearSolverType::sparse_plain}) {
    const Solved tree = solve_with(path, lsq::Factorization::tree);
    const Solved cholmod = solve_with(path, lsq::Factorization::cholmod);
    REQUIRE(tree.summary.converged());
    REQUIRE(cholmod.summary.converged());
    check_same_estimates(tree, cholmod);
    // The same symbolic analysis: the same ordering and factor size, only
    // the numeric factorisation named differently.
    const std::string ordering =
        tree.summary.ordering.substr(0, tree.summary.ordering.find(" flops"));
    CHECK(cholmod.summary.ordering.rfind(ordering, 0) == 0);
    CHECK_THAT(cholmod.summary.ordering, Catch::Contains("CHOLMOD's numeric factorisation"));
  }
}

TEST_CASE("results do not depend on the thread count", "[lsq][solver]") {
  for (const lsq::Factorization factorization : kFactorizations) {
    INFO(factorization_name(factorization) << " factorisation");
    const Solved one = solve_with(lsq::LinearSolverType::sparse_schur, factorization, 1);
    const Solved two = solve_with(lsq::LinearSolverType::sparse_schur, factorization, 2);
    REQUIRE(one.summary.converged());
    REQUIRE(two.summary.converged());
    const double scale = one.values.cwiseAbs().maxCoeff();
    // Different summation order in the per-thread buffers: rounding only.
    CHECK((one.values - two.values).cwiseAbs().maxCoeff() <= 1e-11 * scale);
    CHECK(one.summary.sigma0 == Approx(two.summary.sigma0).epsilon(1e-11));
  }
}

TEST_CASE("estimates recover the simulated truth within their sigmas", "[lsq][solver]") {
  for (const lsq::Factorization factorization : kFactorizations) {
    INFO(factorization_name(factorization) << " factorisation");
    auto bundle = testing::make_pinhole_bundle({});
    lsq::SolverOptions options;
    options.factorization = factorization;
    lsq::Adjustment adjustment(bundle.problem, options);
    const auto summary = adjustment.solve();
    REQUIRE(summary.converged());
    const auto covariance = adjustment.covariance();
    double sum_sq = 0;
    int n = 0;
    for (size_t p = 0; p < bundle.points.size(); ++p) {
      const Eigen::Matrix3d Q = covariance.cofactor(bundle.points[p], bundle.points[p]);
      for (int c = 0; c < 3; ++c) {
        const double sigma = summary.sigma0 * std::sqrt(Q(c, c));
        const double z =
            (bundle.problem.values(bundle.points[p])[c] - bundle.true_points[p][c]) / sigma;
        CHECK(std::abs(z) < 4.5);  // 120 normal deviates: |z| > 4.5 has probability < 1e-3
        sum_sq += z * z;
        ++n;
      }
    }
    // RMS of normalised errors: correlated, but near 1 for a correct covariance.
    CHECK(std::sqrt(sum_sq / n) == Approx(1.0).margin(0.35));
  }
}

TEST_CASE("a datum-free bundle is rejected naming the undetermined parameters", "[lsq][solver]") {
  for (auto path : {lsq::LinearSolverType::sparse_schur, lsq::LinearSolverType::sparse_plain,
                    lsq::LinearSolverType::dense})
    for (const lsq::Factorization factorization : kFactorizations) {
      if (path == lsq::LinearSolverType::dense && factorization != lsq::Factorization::tree)
        continue;  // the dense path has one factorisation of its own
      INFO(factorization_name(factorization) << " factorisation");
      testing::PinholeBundleSpec spec;
      spec.datum = false;
      auto bundle = testing::make_pinhole_bundle(spec);
      lsq::SolverOptions options;
      options.linear_solver = path;
      options.factorization = factorization;
      const auto summary = lsq::solve(bundle.problem, options);
      INFO(summary.message);
      CHECK(summary.termination == lsq::Termination::rank_deficient);
      REQUIRE_FALSE(summary.undetermined_parameters.empty());
      // A free network has 7 datum directions (3 shifts, 3 rotations, scale).
      CHECK_THAT(summary.message, Catch::Contains("7 undetermined"));
      // The message lists the first names; all are parameters of the network.
      CHECK_THAT(summary.message, Catch::Contains(summary.undetermined_parameters.front()));
      for (const auto& name : summary.undetermined_parameters)
        CHECK((name.rfind("photo.", 0) == 0 || name.rfind("point.", 0) == 0 ||
               name.rfind("camera.", 0) == 0));
    }
}

TEST_CASE("a datum-free bundle is rejected on more threads than cores", "[lsq][solver]") {
  // The failed factorisations of the rank checks stop every thread of the
  // tree-parallel factorisation at the same step; one that stopped at
  // another would leave the rest waiting at a barrier (ctest's timeout then
  // fails the test). Oversubscribed threads make such a race likely.
  // CHOLMOD's factorisation, parallel only inside BLAS, runs the same
  // checks on as many BLAS threads.
  testing::PinholeBundleSpec spec;
  spec.datum = false;
  for (const lsq::Factorization factorization : kFactorizations)
    for (auto path : {lsq::LinearSolverType::sparse_schur, lsq::LinearSolverType::sparse_plain})
      for (int threads : {3, 4, 5})
        for (int repeat = 0; repeat < 3; ++repeat) {
          INFO(factorization_name(factorization) << " factorisation, " << threads << " threads");
          auto bundle = testing::make_pinhole_bundle(spec);
          lsq::SolverOptions options;
          options.linear_solver = path;
          options.factorization = factorization;
          options.threads = threads;
          CHECK(lsq::solve(bundle.problem, options).termination ==
                lsq::Termination::rank_deficient);
        }
}

TEST_CASE("an unobserved parameter is named as undetermined", "[lsq][solver]") {
  for (const lsq::Factorization factorization : kFactorizations) {
    INFO(factorization_name(factorization) << " factorisation");
    auto bundle = testing::make_pinhole_bundle({});
    static const auto names =
        std::make_shared<const std::vector<std::string>>(std::vector<std::string>{"a", "b"});
    bundle.problem.add_block("lonely", names, std::vector<double>{1.0, 2.0});
    lsq::SolverOptions options;
    options.factorization = factorization;
    const auto summary = lsq::solve(bundle.problem, options);
    CHECK(summary.termination == lsq::Termination::rank_deficient);
    CHECK_THAT(summary.message, Catch::Contains("lonely.a") && Catch::Contains("lonely.b"));
  }
}
