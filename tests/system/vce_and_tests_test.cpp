// Joint tests over any auxiliary parameters and variance components on many
// small blocks: the full auxiliary cofactor matrix against a dense
// reference inverse, the size of the joint F-test of all strips' heading
// drifts under no drift, and variance factors that neither collapse nor are
// estimated from too little redundancy.
#include "alidade/lsq/adjustment.hpp"
#include "alidade/models/pipeline/adjust_block.hpp"
#include "system/simulated_adjustment.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

using namespace alidade;
using namespace alidade::models;

namespace {

constexpr double kArcmin = std::numbers::pi / 180 / 60;

// 3 strips of 5 photos, a heading rate per strip (none drifting), 4 corner
// control points: the control group's redundancy is about 3.
SimulationSpec strip_drift_spec(std::uint32_t seed) {
  SimulationSpec spec;
  spec.seed = seed;
  spec.flights.front().strips = 3;
  spec.flights.front().photos_per_strip = 5;
  spec.boresight_rad = {3 * kArcmin, -1 * kArcmin, 2 * kArcmin};
  spec.imu_drift_scope = DriftScope::strip;
  spec.imu_rate_rad_s.assign(3, {0, 0, 0});
  return spec;
}

void free_boresight_and_heading_rates(Block& block) {
  block.estimates.push_back({"mount.m1.boresight", std::nullopt, {}});
  block.imu_drift.rate = true;
  block.imu_drift.angles = {false, false, true};
}

AdjustOptions adjust_options() {
  AdjustOptions o;
  o.project = "vce_and_tests.adj";
  o.threads = 2;
  return o;
}

// Indices in auxiliary_names of the strips' heading rates.
std::vector<Eigen::Index> heading_rates(const AdjustmentResult& result) {
  std::vector<Eigen::Index> rows;
  for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(result.auxiliary_names.size()); ++i) {
    const std::string& name = result.auxiliary_names[i];
    if (name.starts_with("imu_drift.") && name.ends_with(".rate.heading")) rows.push_back(i);
  }
  return rows;
}

}  // namespace

// The dense path factors the whole normal matrix (points included) and
// inverts it: every cofactor, from a second formulation of the same
// matrix. Both are Cholesky solutions of a system with condition number
// well below 1e8 here, so they agree to about 1e-8 relative; 1e-6 of
// sqrt(Q_ii Q_jj) leaves room and is far below any statistical use.
TEST_CASE(
    "vce and tests: the auxiliary cofactors of strips that share no observation equal the "
    "dense inverse",
    "[system][vce]") {
  SimulatedBlock sim = simulate(strip_drift_spec(1));
  free_boresight_and_heading_rates(sim.block);
  BlockProblem built = build_problem(sim.block);
  lsq::Problem& problem = built.problem;
  lsq::SolverOptions sparse = testing::test_solver_options();
  sparse.linear_solver = lsq::LinearSolverType::sparse_schur;
  lsq::Adjustment adjustment(problem, sparse);
  REQUIRE(adjustment.solve().converged());
  const lsq::Covariance joint(problem, sparse);
  lsq::SolverOptions dense = sparse;
  dense.linear_solver = lsq::LinearSolverType::dense;
  const lsq::Covariance reference(problem, dense);
  std::vector<lsq::BlockId> auxiliary;
  for (lsq::BlockId b = 0; b < problem.block_count(); ++b)
    if (problem.has_joint_cofactors(b) && !problem.is_block_fixed(b)) auxiliary.push_back(b);
  REQUIRE(auxiliary.size() == 4);  // the boresight and three heading rates
  int pairs_without_observation = 0;
  for (const lsq::BlockId a : auxiliary)
    for (const lsq::BlockId b : auxiliary) {
      INFO(problem.block_name(a) << " / " << problem.block_name(b));
      REQUIRE(joint.has_cofactor(a, b));
      const Eigen::MatrixXd q = joint.cofactor(a, b), q_ref = reference.cofactor(a, b);
      const Eigen::MatrixXd qa = reference.cofactor(a, a), qb = reference.cofactor(b, b);
      for (int i = 0; i < q.rows(); ++i)
        for (int j = 0; j < q.cols(); ++j) {
          const double scale = std::sqrt(qa(i, i) * qb(j, j));
          if (scale == 0) continue;  // a fixed component
          CHECK(std::abs(q(i, j) - q_ref(i, j)) <= 1e-6 * scale);
        }
      const bool strips = problem.block_name(a).starts_with("imu_drift.") &&
                          problem.block_name(b).starts_with("imu_drift.") && a != b;
      pairs_without_observation += strips;
    }
  CHECK(pairs_without_observation == 6);
}

// Monte Carlo over N blocks without drift, vce=on. The joint F-test of the
// three heading rates = 0 at alpha = 0.1 rejects each block with
// probability alpha: binomial, mean alpha N, sd sqrt(N alpha (1 - alpha));
// the count must lie within 3 sd (an interval of about 99.7 %). alpha = 0.1
// makes the lower bound informative as well.
//
// Variance components: the control group (4 points, redundancy about 3)
// is below the minimum redundancy of 10 and keeps its factor exactly 1.
// Every estimated factor is the ratio of a chi^2(r_g) / r_g draw with
// r_g >= 10 (true factor 1): its 0.0005 and 0.9995 quantiles at r_g = 10
// are 0.13 and 3.3, so [0.1, 4] holds a sane estimate in all of the N
// blocks with probability about 0.9 even with three groups, while a
// collapsing factor (falling towards 0 round after round) leaves it.
TEST_CASE(
    "vce and tests: the joint heading drift test rejects alpha of drift-free blocks and no "
    "variance factor collapses",
    "[system][vce]") {
  constexpr int kBlocks = 120;
  constexpr double kAlpha = 0.1;
  int rejected = 0, kept_control = 0, unsettled = 0;
  std::ostringstream log;
  for (int seed = 1; seed <= kBlocks; ++seed) {
    SimulatedBlock sim = simulate(strip_drift_spec(static_cast<std::uint32_t>(seed)));
    free_boresight_and_heading_rates(sim.block);
    sim.block.adjust.vce = true;
    const AdjustmentResult result = adjust_block(sim.block, adjust_options());
    INFO("seed " << seed << ": " << result.summary.message);
    REQUIRE(result.summary.converged());
    const std::vector<Eigen::Index> rows = heading_rates(result);
    REQUIRE(rows.size() == 3);
    const auto h = static_cast<Eigen::Index>(rows.size());
    Eigen::MatrixXd Q(h, h);
    Eigen::VectorXd x(h);
    for (Eigen::Index i = 0; i < h; ++i) {
      const auto p = std::find_if(
          result.parameters.begin(), result.parameters.end(),
          [&](const ParameterResult& q) { return q.name == result.auxiliary_names[rows[i]]; });
      REQUIRE(p != result.parameters.end());
      x(i) = p->value;
      for (Eigen::Index j = 0; j < h; ++j) Q(i, j) = result.auxiliary_cofactors(rows[i], rows[j]);
    }
    REQUIRE(Q.allFinite());
    const lsq::HypothesisTest test =
        lsq::f_test(Eigen::MatrixXd::Identity(h, h), Eigen::VectorXd::Zero(h), x, Q,
                    result.summary.sigma0, static_cast<double>(result.summary.redundancy), kAlpha);
    rejected += test.rejected;
    unsettled += !result.variance_components.settled;
    for (const GroupResult& g : result.groups) {
      INFO(g.name << ": r " << g.redundancy << " factor " << g.variance_factor);
      // Kept or not is decided on the first solve's redundancy, which the
      // re-solves change a little.
      if (g.factor_kept) {
        CHECK(g.redundancy < 11);
        CHECK(g.variance_factor == 1.0);
        kept_control += g.name == "control";
      } else {
        CHECK(g.redundancy > 9);
        CHECK(g.variance_factor > 0.1);
        CHECK(g.variance_factor < 4.0);
      }
    }
  }
  const double mean = kAlpha * kBlocks, sd = std::sqrt(kBlocks * kAlpha * (1 - kAlpha));
  INFO("rejected " << rejected << " of " << kBlocks << ", expected " << mean << " +- " << 3 * sd
                   << "; control kept in " << kept_control << ", not settled in " << unsettled);
  CHECK(std::abs(rejected - mean) <= 3 * sd);
  CHECK(kept_control == kBlocks);
}
