// The tree-parallel supernodal factorisation (lsq::Factorization::tree, the
// default) against CHOLMOD's own numeric factorisation
// (lsq::Factorization::cholmod) on ill-conditioned systems of real
// structure, not only on the diagonally dominant grid of
// tests/lsq/detail/cholmod/supernodal_numeric_test.cpp:
// - the calibration block with a GPS shift per strip, whose lever arm is
//   correlated beyond 0.99 with the strip shifts (the tilts and the crab of
//   1 deg alone separate them);
// - the same block flown with tilts and crab of 0.02 deg: lever arm and
//   shifts nearly dependent (|rho| beyond 0.9999);
// - a Bundle Adjustment in the Large problem (shared data; skipped with a
//   message when absent): thousands of points seen from few cameras;
// - the examples/calibration project through the pipeline of
//   `alidade adjust`, compared in its result.json.
//
// The bound. Both factorisations compute the Cholesky factor of the same
// matrix on the same symbolic analysis. Their rounding errors amount to a
// backward error E of the normal matrix N, small against N's own entries:
// with M = D^-1/2 N D^-1/2 (D = diag N; Cholesky commutes with diagonal
// scaling), ||D^-1/2 E D^-1/2|| = eta, a few units of the rounding eps (the
// worst case grows with the length of the sums; the errors of real sums
// are random and largely cancel): eta = 10 eps here. A step dx solved with
// the factor is then off by N^-1 E dx, whose N-norm is at most
// eta kappa ||dx||_N, kappa = cond(M) (the Schur complement of the reduced
// system is no worse conditioned); and |e_i| / sigma_i <= ||e||_N / sigma0
// for any vector e (Cauchy-Schwarz, sigma_i = sigma0 sqrt(Q_ii)). So two
// runs that take the same steps end within eta kappa sum_k r_k sigma of each
// other, r_k = ||dx_k||_N / sigma0 the correction ratio every iteration
// reports (an upper bound: each step also corrects the errors of those
// before it); their cofactors, from factors of relative difference about
// eta kappa, differ by about that relative amount. kappa is bounded from
// above without any factorisation: lambda_max(M) is at most the largest
// absolute row sum of M (Gershgorin), 1 / lambda_min(M) at most
// trace(M^-1) = sum_i N_ii Q_ii.
#include "system/calibration_spec.hpp"
#include "system/simulated_adjustment.hpp"

#include "alidade/io/formats/bal_file.hpp"
#include "alidade/io/project/project_parser.hpp"
#include "alidade/io/report/result_json.hpp"
#include "alidade/lsq/adjustment.hpp"
#include "alidade/lsq/covariance.hpp"
#include "alidade/models/pipeline/adjust_block.hpp"

#include <nlohmann/json.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

using namespace alidade;

namespace {

constexpr double kEpsilon = std::numeric_limits<double>::epsilon();
using testing::kDeg;

// An adjusted problem with its cofactors.
struct Adjusted {
  std::shared_ptr<lsq::Problem> problem;  // stable address: the covariance points to it
  lsq::SolverSummary summary;
  std::optional<lsq::Covariance> covariance;
};

Adjusted adjust(std::shared_ptr<lsq::Problem> problem, lsq::Factorization factorization) {
  Adjusted out;
  out.problem = std::move(problem);
  lsq::SolverOptions options;
  options.threads = 2;
  options.max_iterations = 50;
  options.factorization = factorization;
  lsq::Adjustment adjustment(*out.problem, options);
  out.summary = adjustment.solve();
  if (out.summary.converged()) out.covariance.emplace(adjustment.covariance());
  return out;
}

// Every free component of the problem (not fixed, in a block not fixed),
// numbered in problem order; -1 for the others.
std::vector<std::int64_t> free_components(const lsq::Problem& problem, std::int64_t& count) {
  std::vector<std::int64_t> index(problem.parameter_count(), -1);
  count = 0;
  for (lsq::BlockId b = 0; b < problem.block_count(); ++b)
    for (int c = 0; c < problem.block_size(b); ++c)
      if (!problem.is_block_fixed(b) && problem.state(b, c) != lsq::ComponentState::fixed)
        index[problem.offset(b) + c] = count++;
  return index;
}

// Calls visit(columns, J) for every active observation: J its whitened
// Jacobian (residual rows, one column per free component it touches, divided
// by the square root of its group's variance factor) and `columns` their
// free-component numbers.
template <typename Visit>
void for_each_whitened_jacobian(const lsq::Problem& problem, const std::vector<std::int64_t>& index,
                                Visit&& visit) {
  for (lsq::ObservationId i = 0; i < problem.observation_count(); ++i) {
    if (!problem.observation(i).active) continue;
    const auto blocks = problem.observation_blocks(i);
    const int m = problem.residual_size(i);
    std::vector<std::vector<double>> storage(blocks.size());
    std::vector<double*> jacobians(blocks.size());
    for (size_t k = 0; k < blocks.size(); ++k) {
      storage[k].resize(static_cast<size_t>(m) * problem.block_size(blocks[k]));
      jacobians[k] = storage[k].data();
    }
    std::vector<double> residual(m);
    REQUIRE(problem.evaluate(i, residual.data(), jacobians.data()));
    std::vector<std::int64_t> columns;
    std::vector<Eigen::VectorXd> jacobian_columns;
    for (size_t k = 0; k < blocks.size(); ++k)
      for (int c = 0; c < problem.block_size(blocks[k]); ++c) {
        const std::int64_t column = index[problem.offset(blocks[k]) + c];
        if (column < 0) continue;
        Eigen::VectorXd j(m);
        for (int row = 0; row < m; ++row)
          j[row] = storage[k][row * problem.block_size(blocks[k]) + c];
        columns.push_back(column);
        jacobian_columns.push_back(j);
      }
    Eigen::MatrixXd J(m, static_cast<Eigen::Index>(columns.size()));
    for (size_t k = 0; k < columns.size(); ++k)
      J.col(static_cast<Eigen::Index>(k)) = jacobian_columns[k];
    const double scale = 1 / std::sqrt(problem.variance_factor(problem.observation(i).group));
    visit(columns, Eigen::MatrixXd(scale * problem.whitening(i) * J));
  }
}

// Upper bound of cond(M), M = D^-1/2 N D^-1/2 over the free components, from
// the Jacobians at the problem's values and the cofactors Q = N^-1:
// (largest absolute row sum of M) * sum_i N_ii Q_ii.
double equilibrated_condition_bound(const lsq::Problem& problem,
                                    const lsq::Covariance& covariance) {
  std::int64_t n = 0;
  const std::vector<std::int64_t> index = free_components(problem, n);
  std::vector<double> diagonal(n, 0.0), row_sum(n, 0.0);
  std::vector<double> prior(n, 0.0);  // 1 / sigma^2 of weighted components
  for (lsq::BlockId b = 0; b < problem.block_count(); ++b)
    for (int c = 0; c < problem.block_size(b); ++c)
      if (index[problem.offset(b) + c] >= 0 && problem.state(b, c) == lsq::ComponentState::weighted)
        prior[index[problem.offset(b) + c]] = 1 / std::pow(problem.prior_sigma(b, c), 2);
  for (std::int64_t k = 0; k < n; ++k) diagonal[k] = prior[k];
  for_each_whitened_jacobian(problem, index, [&](const auto& columns, const Eigen::MatrixXd& J) {
    for (size_t a = 0; a < columns.size(); ++a) diagonal[columns[a]] += J.col(a).squaredNorm();
  });
  // |M_ij| <= sum over observations of |(J^T J)_ij| / sqrt(N_ii N_jj).
  for (std::int64_t k = 0; k < n; ++k) row_sum[k] = prior[k] / diagonal[k];
  for_each_whitened_jacobian(problem, index, [&](const auto& columns, const Eigen::MatrixXd& J) {
    const Eigen::MatrixXd JtJ = J.transpose() * J;
    for (size_t a = 0; a < columns.size(); ++a)
      for (size_t b = 0; b < columns.size(); ++b)
        row_sum[columns[a]] +=
            std::abs(JtJ(a, b)) / std::sqrt(diagonal[columns[a]] * diagonal[columns[b]]);
  });
  double trace = 0;
  for (lsq::BlockId b = 0; b < problem.block_count(); ++b) {
    if (problem.is_block_fixed(b)) continue;
    const Eigen::MatrixXd Q = covariance.cofactor(b, b);
    for (int c = 0; c < problem.block_size(b); ++c)
      if (const std::int64_t k = index[problem.offset(b) + c]; k >= 0)
        trace += diagonal[k] * Q(c, c);
  }
  return *std::max_element(row_sum.begin(), row_sum.end()) * trace;
}

// Largest difference of the two runs' estimates in units of the sigma of
// the first, and largest relative difference of their sigmas.
struct Difference {
  double estimates_in_sigma = 0;
  double sigmas_relative = 0;
};

Difference difference(const Adjusted& a, const Adjusted& b) {
  Difference d;
  const lsq::Problem& pa = *a.problem;
  const lsq::Problem& pb = *b.problem;
  for (lsq::BlockId block = 0; block < pa.block_count(); ++block) {
    if (pa.is_block_fixed(block)) continue;
    const Eigen::MatrixXd qa = a.covariance->cofactor(block, block);
    const Eigen::MatrixXd qb = b.covariance->cofactor(block, block);
    for (int c = 0; c < pa.block_size(block); ++c) {
      if (pa.state(block, c) == lsq::ComponentState::fixed) continue;
      const double sigma_a = a.summary.sigma0 * std::sqrt(qa(c, c));
      const double sigma_b = b.summary.sigma0 * std::sqrt(qb(c, c));
      d.estimates_in_sigma = std::max(
          d.estimates_in_sigma, std::abs(pa.values(block)[c] - pb.values(block)[c]) / sigma_a);
      d.sigmas_relative = std::max(d.sigmas_relative, std::abs(sigma_a - sigma_b) / sigma_a);
    }
  }
  return d;
}

double correction_ratio_sum(const lsq::SolverSummary& summary) {
  double sum = 0;
  for (const lsq::IterationInfo& info : summary.log) sum += info.max_correction_ratio;
  return sum;
}

// Largest |rho| between a component of the block named `a` and one of any
// block whose name starts with `b_prefix` and ends with `b_suffix`.
double strongest_correlation(const Adjusted& adjusted, const std::string& a,
                             const std::string& b_prefix, const std::string& b_suffix) {
  const lsq::Problem& problem = *adjusted.problem;
  lsq::BlockId block_a = -1;
  for (lsq::BlockId b = 0; b < problem.block_count(); ++b)
    if (problem.block_name(b) == a) block_a = b;
  REQUIRE(block_a >= 0);
  const Eigen::MatrixXd qa = adjusted.covariance->cofactor(block_a, block_a);
  double strongest = 0;
  for (lsq::BlockId b = 0; b < problem.block_count(); ++b) {
    const std::string& name = problem.block_name(b);
    if (name.rfind(b_prefix, 0) != 0 || !name.ends_with(b_suffix)) continue;
    const Eigen::MatrixXd qab = adjusted.covariance->cofactor(block_a, b);
    const Eigen::MatrixXd qb = adjusted.covariance->cofactor(b, b);
    for (int i = 0; i < qab.rows(); ++i)
      for (int j = 0; j < qab.cols(); ++j)
        strongest = std::max(strongest, std::abs(qab(i, j)) / std::sqrt(qa(i, i) * qb(j, j)));
  }
  return strongest;
}

// Adjusts two copies of a problem, with the tree-parallel factorisation and
// with CHOLMOD's, and checks that they agree within the bound of the header.
// Returns the adjustment with CHOLMOD's factorisation.
Adjusted check_factorisations_agree(
    const std::function<std::shared_ptr<lsq::Problem>()>& make_problem) {
  const Adjusted tree = adjust(make_problem(), lsq::Factorization::tree);
  Adjusted cholmod = adjust(make_problem(), lsq::Factorization::cholmod);
  INFO(tree.summary.message << " / " << cholmod.summary.message);
  REQUIRE(tree.summary.converged());
  REQUIRE(cholmod.summary.converged());
  // The same steps: the same iterations, each accepted or rejected alike.
  REQUIRE(tree.summary.log.size() == cholmod.summary.log.size());
  for (size_t k = 0; k < tree.summary.log.size(); ++k)
    CHECK(tree.summary.log[k].accepted == cholmod.summary.log[k].accepted);
  const double kappa = equilibrated_condition_bound(*cholmod.problem, *cholmod.covariance);
  const double backward_error = 10 * kEpsilon;
  const double estimate_bound = backward_error * kappa * correction_ratio_sum(cholmod.summary);
  const double sigma_bound = backward_error * kappa;
  const Difference d = difference(cholmod, tree);
  INFO(cholmod.summary.unknowns << " unknowns, cond(M) <= " << kappa
                                << ", sum of correction ratios "
                                << correction_ratio_sum(cholmod.summary)
                                << "; estimates differ by up to " << d.estimates_in_sigma
                                << " sigma (bound " << estimate_bound << "), sigmas by "
                                << d.sigmas_relative << " relative (bound " << sigma_bound << ")");
  // The bound must say something: far below a sigma.
  REQUIRE(estimate_bound < 1e-3);
  CHECK(d.estimates_in_sigma <= estimate_bound);
  CHECK(d.sigmas_relative <= sigma_bound);
  CHECK(tree.summary.sigma0 == Approx(cholmod.summary.sigma0).epsilon(sigma_bound));
  return cholmod;
}

// The calibration block of tests/system/calibration_block_test.cpp with a
// GPS shift per strip (x, y, z) and the camera, lever arm, boresight and
// heading drifts free; tilts and crab of `attitude_sigma_rad`.
models::SimulatedBlock strip_shift_block(double attitude_sigma_rad) {
  models::SimulationSpec spec = testing::calibration_spec();
  spec.gps_drift_scope = models::DriftScope::strip;  // the same shift in every strip
  spec.tilt_sigma_rad = attitude_sigma_rad;
  spec.crab_sigma_rad = attitude_sigma_rad;
  models::SimulatedBlock simulated = models::simulate(spec);
  testing::free_calibration(simulated.block);
  simulated.block.gps_drift.shift = true;
  return simulated;
}

// The problem of a simulated block, built as `alidade adjust` builds it; the
// BlockProblem that holds it (and the models it points to) lives as long.
std::function<std::shared_ptr<lsq::Problem>()> block_problem(const models::Block& block) {
  return [&block] {
    auto built = std::make_shared<models::BlockProblem>(models::build_problem(block));
    return std::shared_ptr<lsq::Problem>(built, &built->problem);
  };
}

}  // namespace

TEST_CASE("factorisations: tree-parallel and CHOLMOD's agree on a block with a GPS shift per strip",
          "[system][factorization]") {
  const models::SimulatedBlock simulated = strip_shift_block(1.0 * kDeg);
  const Adjusted adjusted = check_factorisations_agree(block_problem(simulated.block));
  const double rho = strongest_correlation(adjusted, "mount.m1.lever", "gps_drift.", ".shift");
  // The lever arm and the strip shifts part only by the tilts and the crab.
  CHECK(rho > 0.99);
}

TEST_CASE("factorisations: tree-parallel and CHOLMOD's agree on a nearly singular lever arm",
          "[system][factorization]") {
  // Tilts and crab of 0.02 deg leave the lever arm and the strip shifts
  // nearly dependent (without them the system is singular:
  // tests/system/calibration_block_test.cpp).
  const models::SimulatedBlock simulated = strip_shift_block(0.02 * kDeg);
  const Adjusted adjusted = check_factorisations_agree(block_problem(simulated.block));
  const double rho = strongest_correlation(adjusted, "mount.m1.lever", "gps_drift.", ".shift");
  CHECK(rho > 0.9999);
}

TEST_CASE("factorisations: tree-parallel and CHOLMOD's agree on a BAL problem",
          "[system][factorization]") {
  const std::filesystem::path file =
      std::filesystem::path(ALIDADE_SHARED_DATA_DIR) / "bal" / "problem-21-11315-pre.txt.bz2";
  if (!std::filesystem::exists(file)) {
    WARN(file.string() << " absent: test skipped");
    return;
  }
  const io::BalProblem bal = io::read_bal_file(file);
  check_factorisations_agree(
      [&bal] { return std::make_shared<lsq::Problem>(io::make_bal_problem(bal)); });
}

namespace {

// Relative difference |x - y| / max(|x|, |y|) (0 when both are 0).
double relative(double x, double y) {
  const double scale = std::max(std::abs(x), std::abs(y));
  return scale > 0 ? std::abs(x - y) / scale : 0.0;
}

// The largest difference between two result.json documents of the same
// project, by kind: the estimates, their sigmas and t-values and the
// statistics of the whole adjustment relative to themselves, correlations
// (in [-1, 1]) and auxiliary cofactors (in units of sqrt(Q_ii Q_jj))
// absolute, residuals in units of their observation's sigma.
struct ResultDifference {
  double estimates = 0, statistics = 0, correlations = 0, residuals_in_sigma = 0;
};

ResultDifference result_difference(const nlohmann::json& a, const nlohmann::json& b) {
  ResultDifference d;
  auto widen = [](double& largest, double value) { largest = std::max(largest, value); };
  REQUIRE(a.at("parameters").size() == b.at("parameters").size());
  for (size_t k = 0; k < a.at("parameters").size(); ++k) {
    const auto &p = a["parameters"][k], &q = b["parameters"][k];
    REQUIRE(p.at("name") == q.at("name"));
    for (const char* key : {"value", "sigma", "t_value"})
      if (p.at(key).is_number()) widen(d.estimates, relative(p[key], q.at(key)));
  }
  for (const char* key : {"sigma0", "redundancy", "iterations"})
    widen(d.statistics, relative(a.at(key), b.at(key)));
  widen(d.statistics, relative(a["global_test"]["statistic"], b["global_test"]["statistic"]));
  for (size_t k = 0; k < a.at("tests").size(); ++k)
    widen(d.statistics, relative(a["tests"][k]["statistic"], b["tests"][k]["statistic"]));
  for (size_t k = 0; k < a.at("groups").size(); ++k)
    widen(d.statistics,
          relative(a["groups"][k]["estimated_factor"], b["groups"][k]["estimated_factor"]));
  REQUIRE(a.at("correlations").size() == b.at("correlations").size());
  for (size_t k = 0; k < a["correlations"].size(); ++k)
    widen(d.correlations, std::abs(a["correlations"][k]["rho"].get<double>() -
                                   b["correlations"][k]["rho"].get<double>()));
  const auto &qa = a["auxiliary_cofactors"]["matrix"], &qb = b["auxiliary_cofactors"]["matrix"];
  for (size_t i = 0; i < qa.size(); ++i)
    for (size_t j = 0; j < qa.size(); ++j) {
      // Null: a pair outside the selected inverse, in both.
      REQUIRE(qa[i][j].is_null() == qb[i][j].is_null());
      if (qa[i][j].is_null()) continue;
      widen(d.correlations, std::abs(qa[i][j].get<double>() - qb[i][j].get<double>()) /
                                std::sqrt(qa[i][i].get<double>() * qa[j][j].get<double>()));
    }
  REQUIRE(a.at("observations").size() == b.at("observations").size());
  for (size_t k = 0; k < a["observations"].size(); ++k) {
    const auto &o = a["observations"][k], &p = b["observations"][k];
    for (size_t c = 0; c < o.at("residual").size(); ++c)
      widen(d.residuals_in_sigma,
            std::abs(o["residual"][c].get<double>() - p["residual"][c].get<double>()) /
                o["sigma"][c].get<double>());
  }
  return d;
}

// result.json of `alidade adjust` on the project (models::adjust_block, the
// pipeline the command runs, and io::write_result_json, what it writes).
nlohmann::json result_json(const std::filesystem::path& project, lsq::Factorization factorization) {
  models::AdjustOptions options;
  options.project = project.string();
  options.threads = 2;
  options.factorization = factorization;
  const models::AdjustmentResult result = models::adjust_block(io::parse_project(project), options);
  INFO(result.summary.message);
  REQUIRE(result.summary.converged());
  std::ostringstream out;
  io::write_result_json(result, out);
  return nlohmann::json::parse(out.str());
}

}  // namespace

TEST_CASE("factorisations: the calibration example gives the same estimates with either",
          "[system][factorization]") {
  const std::filesystem::path project =
      std::filesystem::path(ALIDADE_SOURCE_DIR) / "examples" / "calibration" / "calibration.adj";
  const nlohmann::json tree = result_json(project, lsq::Factorization::tree);
  const nlohmann::json cholmod = result_json(project, lsq::Factorization::cholmod);
  REQUIRE(tree.at("parameters").size() > 1000);
  const ResultDifference d = result_difference(tree, cholmod);
  INFO("estimates " << d.estimates << ", statistics " << d.statistics << ", correlations "
                    << d.correlations << ", residuals " << d.residuals_in_sigma << " sigma");
  // 1e-9 relative, as `alidade adjust` promises: the two runs differ by
  // rounding only (a few 1e-11 sigma on the strip-shift block of the same
  // design above), and every estimate here is at least a third of its sigma.
  CHECK(d.estimates <= 1e-9);
  CHECK(d.statistics <= 1e-9);
  CHECK(d.correlations <= 1e-9);
  // A unit in the last place of a northing (9e-10 m) moves an image point of
  // this 1:5000 block by 2e-13 m, 5e-8 of its 3.6 um sigma: two of them.
  CHECK(d.residuals_in_sigma <= 1e-7);
  // Not compared: the tests of single observations (w, tau, the block test).
  // They rest on R = I - A Q_xx A^T P, formed by cancellation where an
  // observation's redundancy number is small (1e-5 for some here): there
  // differences of 1e-9 in the cofactors become relative differences of
  // 1e-6 in w and of order one in the block test, between any two correct
  // factorisations (the thread count of one alone changes it as much).
}
