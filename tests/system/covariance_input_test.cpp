// Sigmas as users write them, through parser, writer, problem builder and
// adjustment: a vector group default of the `sigma` record gives the same
// adjustment as the same sigmas written on every record; a full GPS
// covariance (`cov=`) weights with P = C^-1 exactly as a dense Gauss-Newton
// reference built with Eigen from the observation models' Jacobians and the
// given matrices C computes it, and the w-tests of correlated components are
// those of the dense Q_vv = Q_ll - A Q_xx A^T.
#include "alidade/io/project/project_parser.hpp"
#include "alidade/io/project/project_writer.hpp"
#include "alidade/lsq/statistics.hpp"
#include "system/simulated_adjustment.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/SparseCore>
#include <catch2/catch.hpp>

#include <sstream>

using namespace alidade;
using namespace alidade::models;

namespace {

// Writes the block as a project and parses it back.
Block round_trip(const Block& block) {
  std::ostringstream text;
  io::write_project(block, text);
  return io::parse_project_text(text.str(), "written.adj");
}

// Two strips of six photos with GPS, IMU and corner control; the lever arm,
// boresight and IMU heading drift free, so that the model fits (sigma0 ~ 1).
Block small_simulated_block() {
  Block block = simulate(testing::small_spec(11)).block;
  testing::free_auxiliaries(block);
  return block;
}

// Every record of the block without a sigma of its own (-1), control
// coordinates held fixed (sigma 0) kept.
void clear_record_sigmas(Block& block) {
  for (auto& image : block.images) image.sigma_m.setConstant(-1);
  for (auto& gps : block.gps) gps.sigma_m.setConstant(-1);
  for (auto& imu : block.imu) imu.sigma_rad.setConstant(-1);
  for (auto& point : block.points)
    for (int c = 0; c < 3; ++c)
      if (point.sigma_m[c] != 0) point.sigma_m[c] = -1;
}

// The group defaults written on every record, and other defaults for the group.
void write_defaults_on_records(Block& block) {
  for (auto& image : block.images) image.sigma_m = block.sigmas.image_m;
  for (auto& gps : block.gps) gps.sigma_m = block.sigmas.gps_m;
  for (auto& imu : block.imu) imu.sigma_rad = block.sigmas.imu_rad;
  for (auto& point : block.points)
    for (int c = 0; c < 3; ++c)
      if (point.sigma_m[c] != 0) point.sigma_m[c] = block.sigmas.control_m[c];
  block.sigmas = DefaultSigmas{};
  block.sigmas.gps_m *= 7;  // must not be used
}

// A correlated GPS covariance: sigmas 4, 5, 8 cm (frame axes) with
// correlations 0.6 (XY), -0.3 (XZ), 0.2 (YZ).
Eigen::Matrix3d correlated_gps_covariance_m2() {
  const Eigen::Vector3d sigma_m(0.04, 0.05, 0.08);
  Eigen::Matrix3d correlation;
  correlation << 1, 0.6, -0.3, 0.6, 1, 0.2, -0.3, 0.2, 1;
  const Eigen::Matrix3d covariance = sigma_m.asDiagonal() * correlation * sigma_m.asDiagonal();
  return covariance.selfadjointView<Eigen::Upper>();  // symmetric to the last bit
}

double relative_difference(double a, double b) {
  return std::abs(a - b) / std::max({std::abs(a), std::abs(b), 1e-300});
}

// The unwhitened residuals of every observation at the problem's values.
Eigen::VectorXd residuals(const lsq::Problem& problem) {
  Eigen::VectorXd v(problem.observation_component_count());
  Eigen::Index row = 0;
  for (lsq::ObservationId i = 0; i < problem.observation_count(); ++i) {
    REQUIRE(problem.evaluate(i, v.data() + row, nullptr));
    row += problem.residual_size(i);
  }
  return v.head(row);
}

}  // namespace

TEST_CASE("covariance input: a vector sigma default equals the same sigmas on every record",
          "[system][covariance_input]") {
  Block defaults = small_simulated_block();
  clear_record_sigmas(defaults);
  defaults.sigmas.image_m = {4e-6, 6e-6};
  defaults.sigmas.gps_m = {0.04, 0.05, 0.08};
  defaults.sigmas.imu_rad = {0.002 * std::numbers::pi / 180, 0.003 * std::numbers::pi / 180,
                             0.006 * std::numbers::pi / 180};
  defaults.sigmas.control_m = {0.02, 0.03, 0.05};
  Block on_records = defaults;
  write_defaults_on_records(on_records);

  // Through the project text: the writer writes the vectors, the parser reads them.
  const testing::AdjustedBlock a = testing::adjust(round_trip(defaults));
  const testing::AdjustedBlock b = testing::adjust(round_trip(on_records));
  INFO(a.summary.message << " / " << b.summary.message);
  REQUIRE(a.summary.converged());
  REQUIRE(b.summary.converged());
  REQUIRE(a.covariance);
  REQUIRE(b.covariance);
  const lsq::Problem& pa = a.built->problem;
  const lsq::Problem& pb = b.built->problem;
  REQUIRE(pa.parameter_count() == pb.parameter_count());
  REQUIRE(pa.observation_count() == pb.observation_count());

  // The same numbers enter the same computation, so 1e-12 relative holds
  // with a margin of the order of 1e4 (identical up to summation order).
  double worst_value = 0, worst_sigma = 0, worst_residual = 0;
  for (Eigen::Index k = 0; k < pa.parameter_count(); ++k)
    worst_value =
        std::max(worst_value, relative_difference(pa.all_values()[k], pb.all_values()[k]));
  for (lsq::BlockId block = 0; block < pa.block_count(); ++block) {
    if (pa.is_block_fixed(block)) continue;
    for (int c = 0; c < pa.block_size(block); ++c)
      worst_sigma =
          std::max(worst_sigma, relative_difference(a.sigma(block, c), b.sigma(block, c)));
  }
  const Eigen::VectorXd va = residuals(pa), vb = residuals(pb);
  REQUIRE(va.size() == vb.size());
  for (Eigen::Index k = 0; k < va.size(); ++k)
    worst_residual = std::max(worst_residual, relative_difference(va[k], vb[k]));
  INFO("relative differences: values " << worst_value << ", sigmas " << worst_sigma
                                       << ", residuals " << worst_residual);
  CHECK(worst_value <= 1e-12);
  CHECK(worst_sigma <= 1e-12);
  CHECK(worst_residual <= 1e-12);
  CHECK(relative_difference(a.summary.sigma0, b.summary.sigma0) <= 1e-12);
}

namespace {

// The unknowns of a problem: every component of a non-fixed block that is
// not held fixed, as dense columns.
struct Columns {
  std::vector<Eigen::Index> of_value;  // per component of all_values(); -1: fixed
  Eigen::Index count = 0;
};

Columns unknown_columns(const lsq::Problem& problem) {
  Columns out;
  out.of_value.assign(problem.parameter_count(), -1);
  for (lsq::BlockId b = 0; b < problem.block_count(); ++b) {
    if (problem.is_block_fixed(b)) continue;
    for (int c = 0; c < problem.block_size(b); ++c)
      if (problem.state(b, c) != lsq::ComponentState::fixed)
        out.of_value[problem.offset(b) + c] = out.count++;
  }
  return out;
}

// A dense Gauss-Markov adjustment, independent of lsq's sparse solver: the
// design matrix A from the observation models' Jacobians, the full weight
// matrix P = C^-1 from the covariances C given per observation, for a problem
// without weighted unknowns (priors); Gauss-Newton on N dx = -A^T P v.
struct DenseAdjustment {
  Eigen::VectorXd values;         // laid out like all_values()
  Eigen::MatrixXd A, PA, Qxx;     // PA = P A
  Eigen::SparseMatrix<double> P;  // block diagonal
  Eigen::VectorXd v;
  double sigma0 = 0;
};

void linearise(const lsq::Problem& problem, const Columns& columns,
               const std::vector<Eigen::MatrixXd>& covariances, DenseAdjustment& out) {
  const Eigen::Index rows = problem.observation_component_count();
  out.A = Eigen::MatrixXd::Zero(rows, columns.count);
  std::vector<Eigen::Triplet<double>> weights;
  out.v = Eigen::VectorXd::Zero(rows);
  Eigen::Index row = 0;
  for (lsq::ObservationId i = 0; i < problem.observation_count(); ++i) {
    const auto blocks = problem.observation_blocks(i);
    const int m = problem.residual_size(i);
    std::vector<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> jacobian;
    std::vector<double*> pointers;
    for (const lsq::BlockId b : blocks) jacobian.emplace_back(m, problem.block_size(b));
    for (auto& j : jacobian) pointers.push_back(j.data());
    REQUIRE(problem.evaluate(i, out.values.data(), out.v.data() + row, pointers.data()));
    for (std::size_t k = 0; k < blocks.size(); ++k)
      for (int c = 0; c < problem.block_size(blocks[k]); ++c) {
        const Eigen::Index column = columns.of_value[problem.offset(blocks[k]) + c];
        if (column >= 0) out.A.block(row, column, m, 1) += jacobian[k].col(c);
      }
    const Eigen::MatrixXd weight = covariances[i].inverse();
    for (int a = 0; a < m; ++a)
      for (int c = 0; c < m; ++c) weights.emplace_back(row + a, row + c, weight(a, c));
    row += m;
  }
  out.A.conservativeResize(row, Eigen::NoChange);
  out.v.conservativeResize(row);
  out.P.resize(row, row);
  out.P.setFromTriplets(weights.begin(), weights.end());
  out.PA = out.P * out.A;
}

DenseAdjustment dense_adjustment(const lsq::Problem& problem,
                                 const std::vector<Eigen::MatrixXd>& covariances) {
  const Columns columns = unknown_columns(problem);
  DenseAdjustment out;
  out.values = problem.all_values();
  Eigen::MatrixXd N;
  for (int iteration = 0; iteration < 10; ++iteration) {
    linearise(problem, columns, covariances, out);
    N = out.A.transpose() * out.PA;
    const Eigen::VectorXd dx = N.ldlt().solve(-(out.PA.transpose() * out.v));
    for (Eigen::Index k = 0; k < out.values.size(); ++k)
      if (columns.of_value[k] >= 0) out.values[k] += dx[columns.of_value[k]];
  }
  linearise(problem, columns, covariances, out);
  N = out.A.transpose() * out.PA;
  out.Qxx = N.ldlt().solve(Eigen::MatrixXd::Identity(columns.count, columns.count));
  const double redundancy = static_cast<double>(out.A.rows() - out.A.cols());
  out.sigma0 = std::sqrt(out.v.dot(out.P * out.v) / redundancy);
  return out;
}

bool has_weighted_unknowns(const lsq::Problem& problem) {
  for (lsq::BlockId b = 0; b < problem.block_count(); ++b)
    for (int c = 0; c < problem.block_size(b); ++c)
      if (!problem.is_block_fixed(b) && problem.state(b, c) == lsq::ComponentState::weighted)
        return true;
  return false;
}

// The covariance of every observation as the project gives it: cov= for
// GPS, the (diagonal) sigmas for the others, independent of the builder.
std::vector<Eigen::MatrixXd> given_covariances(const BlockProblem& built, const Block& block) {
  std::vector<Eigen::MatrixXd> covariances;
  for (lsq::ObservationId i = 0; i < built.problem.observation_count(); ++i) {
    const ObservationSource& source = built.source[i];
    if (source.kind == ObservationKind::gps)
      covariances.push_back(*block.gps[source.index].covariance_m2);
    else
      covariances.push_back(built.problem.covariance(i));
  }
  return covariances;
}

// Largest |x - x_dense| / sigma and |Q - Q_dense| / sqrt(Q_ii Q_jj) over the
// unknowns and the cofactor blocks of each parameter block.
std::pair<double, double> differences_from_dense(const testing::AdjustedBlock& adjusted,
                                                 const DenseAdjustment& dense) {
  const lsq::Problem& problem = adjusted.built->problem;
  const Columns columns = unknown_columns(problem);
  double worst_estimate = 0, worst_cofactor = 0;
  for (lsq::BlockId b = 0; b < problem.block_count(); ++b) {
    if (problem.is_block_fixed(b)) continue;
    const Eigen::MatrixXd Q = adjusted.covariance->cofactor(b, b);
    for (int c = 0; c < problem.block_size(b); ++c) {
      const Eigen::Index k = problem.offset(b) + c;
      const Eigen::Index column = columns.of_value[k];
      if (column < 0) continue;
      const double sigma = dense.sigma0 * std::sqrt(dense.Qxx(column, column));
      worst_estimate =
          std::max(worst_estimate, std::abs(problem.all_values()[k] - dense.values[k]) / sigma);
      for (int d = 0; d < problem.block_size(b); ++d) {
        const Eigen::Index other = columns.of_value[problem.offset(b) + d];
        if (other < 0) continue;
        const double scale = std::sqrt(dense.Qxx(column, column) * dense.Qxx(other, other));
        worst_cofactor =
            std::max(worst_cofactor, std::abs(Q(c, d) - dense.Qxx(column, other)) / scale);
      }
    }
  }
  return {worst_estimate, worst_cofactor};
}

// Largest shift of a projection centre between two adjustments, in sigmas of the first.
double largest_centre_shift(const testing::AdjustedBlock& a, const testing::AdjustedBlock& b) {
  double largest = 0;
  for (std::size_t p = 0; p < a.built->photo.size(); ++p) {
    const lsq::BlockId photo_a = a.built->photo[p], photo_b = b.built->photo[p];
    for (int c = 0; c < 3; ++c) {
      const double shift =
          a.built->problem.values(photo_a)[c] - b.built->problem.values(photo_b)[c];
      largest = std::max(largest, std::abs(shift) / a.sigma(photo_a, c));
    }
  }
  return largest;
}

// Largest differences of lsq's w-tests and redundancy numbers of the GPS
// components from (P v)_i / sqrt((P Q_vv P)_ii) and (Q_vv P)_ii with the
// dense Q_vv = C - A Q_xx A^T (a priori sigma0 = 1), so that
// P Q_vv P = P - (P A) Q_xx (P A)^T and Q_vv P = I - A Q_xx (P A)^T.
std::pair<double, double> gps_test_differences(const testing::AdjustedBlock& adjusted,
                                               const DenseAdjustment& dense) {
  const lsq::Reliability reliability = lsq::compute_reliability(
      adjusted.built->problem, *adjusted.covariance, adjusted.summary.sigma0, lsq::TestSettings{});
  const Eigen::VectorXd Pv = dense.P * dense.v;
  double worst_w = 0, worst_r = 0;
  for (const lsq::ObservationId i : adjusted.built->gps_observation) {
    for (int c = 0; c < 3; ++c) {
      const Eigen::Index row = reliability.first[i] + c;
      const Eigen::VectorXd pa = dense.PA.row(row).transpose();
      const Eigen::VectorXd qxx_pa = dense.Qxx * pa;
      const double w = Pv[row] / std::sqrt(dense.P.coeff(row, row) - pa.dot(qxx_pa));
      const double r = 1 - dense.A.row(row).transpose().dot(qxx_pa);
      worst_w = std::max(worst_w, std::abs(reliability.w[row] - w));
      worst_r = std::max(worst_r, std::abs(reliability.redundancy[row] - r));
    }
  }
  return {worst_w, worst_r};
}

}  // namespace

TEST_CASE("covariance input: a correlated GPS cov= weights as a dense P = C^-1 reference",
          "[system][covariance_input]") {
  Block block = small_simulated_block();
  for (auto& gps : block.gps) {
    gps.sigma_m.setConstant(-1);
    gps.covariance_m2 = correlated_gps_covariance_m2();
  }
  const Block parsed = round_trip(block);  // cov= written and read back
  REQUIRE(parsed.gps.size() == block.gps.size());
  REQUIRE(parsed.gps[0].covariance_m2);
  CHECK((*parsed.gps[0].covariance_m2 - correlated_gps_covariance_m2()).norm() == 0);

  const BlockProblem initial = build_problem(parsed);
  REQUIRE_FALSE(has_weighted_unknowns(initial.problem));
  const DenseAdjustment dense =
      dense_adjustment(initial.problem, given_covariances(initial, parsed));
  const testing::AdjustedBlock adjusted = testing::adjust(parsed);
  INFO(adjusted.summary.message << adjusted.covariance_error);
  REQUIRE(adjusted.summary.converged());
  REQUIRE(adjusted.covariance);
  const auto [worst_estimate, worst_cofactor] = differences_from_dense(adjusted, dense);
  INFO("largest |x - x_dense| / sigma "
       << worst_estimate << ", largest |Q - Q_dense| / sqrt(Q_ii Q_jj) " << worst_cofactor
       << ", sigma0 " << adjusted.summary.sigma0 << " dense " << dense.sigma0);
  // lsq stops once sqrt(dx^T N dx) / sigma0 is below its tolerance (1e-8),
  // the dense reference after 10 Gauss-Newton steps: measured 7e-8 sigma
  // apart, so 1e-6 sigma is a margin of ten. The cofactors are two direct
  // solutions of the same normal equations (sparse supernodal Cholesky,
  // dense LDL^T), equal to the condition number times the rounding unit:
  // measured 2.5e-10 of sqrt(Q_ii Q_jj) with the free lever arm and
  // boresight, so 1e-8 leaves a margin of forty.
  CHECK(worst_estimate < 1e-6);
  CHECK(worst_cofactor < 1e-8);
  CHECK(relative_difference(adjusted.summary.sigma0, dense.sigma0) < 1e-9);

  // The correlations matter: with the diagonal of C only, the projection
  // centres move by far more than the agreement above (measured 0.7 sigma).
  Block diagonal = parsed;
  for (auto& gps : diagonal.gps) {
    gps.sigma_m = gps.covariance_m2->diagonal().cwiseSqrt();
    gps.covariance_m2.reset();
  }
  const testing::AdjustedBlock uncorrelated = testing::adjust(diagonal);
  REQUIRE(uncorrelated.summary.converged());
  const double shift = largest_centre_shift(adjusted, uncorrelated);
  INFO("largest shift of a projection centre without the correlations: " << shift << " sigma");
  CHECK(shift > 1e-2);

  const auto [worst_w, worst_r] = gps_test_differences(adjusted, dense);
  INFO("largest w-test difference " << worst_w << ", redundancy number " << worst_r);
  // w is a unitless test value of order 1, r within 0..1, both formed from
  // the cofactors compared above: measured 4e-8 (w) and 1e-11 (r).
  CHECK(worst_w < 1e-6);
  CHECK(worst_r < 1e-6);
}
