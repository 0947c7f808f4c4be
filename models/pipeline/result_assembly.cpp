// Filling an AdjustmentResult from an adjusted block (see result_assembly.hpp).
#include "alidade/models/pipeline/result_assembly.hpp"

#include "alidade/base/huge_pages.hpp"
#include "alidade/lsq/statistics.hpp"
#include "alidade/models/observations/calibration_prior.hpp"
#include "alidade/models/observations/observation_kind.hpp"
#include "alidade/models/photogrammetry/direct_georeferencing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace alidade::models {
namespace {

constexpr double kCorrelationThreshold = 0.9;
const double kNaN = std::numeric_limits<double>::quiet_NaN();

// Per lsq block: whether it is a photo or point block (not auxiliary).
std::vector<bool> photo_or_point_blocks(const models::BlockProblem& built) {
  std::vector<bool> marked(built.problem.block_count(), false);
  for (const lsq::BlockId b : built.photo)
    if (b >= 0) marked[b] = true;
  for (const lsq::BlockId b : built.point)
    if (b >= 0) marked[b] = true;
  return marked;
}

// One reported block's parameters into parameters[first ...]; each block's
// entries are independent of the others', so the blocks fill in parallel.
void fill_block_parameters(const lsq::Problem& problem, const models::Block& block,
                           const lsq::Covariance& covariance, const Eigen::VectorXd& given,
                           double sigma0, lsq::BlockId b, bool is_auxiliary,
                           ParameterResult* parameters) {
  const Eigen::MatrixXd q = covariance.cofactor(b, b);
  const auto values = problem.values(b);
  for (int c = 0; c < problem.block_size(b); ++c) {
    ParameterResult& parameter = parameters[c];
    parameter.name = problem.component_name(b, c);
    parameter.value = values[c];
    parameter.given = given(problem.offset(b) + c);
    parameter.difference = parameter.value - parameter.given;
    parameter.auxiliary = is_auxiliary;
    const auto state = problem.state(b, c);
    const ReportedState reported = reported_state(problem, block, b, c, is_auxiliary);
    parameter.state = reported.state;
    parameter.prior_sigma = reported.prior_sigma;
    if (state != lsq::ComponentState::fixed) {
      parameter.sigma = sigma0 * std::sqrt(std::max(q(c, c), 0.0));
      if (is_auxiliary && parameter.sigma > 0)
        parameter.t_value = parameter.difference / parameter.sigma;
    }
  }
}

}  // namespace

void describe_source(const models::Block& block, const models::ObservationSource& source,
                     std::string& photo, std::string& point) {
  const ObservationKindInfo& kind = describe(source.kind);
  if (const int p = kind.photo(block, source.index); p >= 0)
    photo = block.photos[static_cast<std::size_t>(p)].id;
  if (const int q = kind.point(block, source.index); q >= 0)
    point = block.points[static_cast<std::size_t>(q)].id;
}

void fill_parameters(const models::BlockProblem& built, const lsq::Covariance& covariance,
                     const Eigen::VectorXd& given, double sigma0, AdjustmentResult& result) {
  const lsq::Problem& problem = built.problem;
  const std::vector<bool> photo_or_point = photo_or_point_blocks(built);
  // The reported blocks in order, each with the index of its first entry.
  std::vector<lsq::BlockId> reported;
  std::vector<std::size_t> first;
  std::size_t count = result.parameters.size();
  for (lsq::BlockId b = 0; b < problem.block_count(); ++b) {
    if (!built.reported[b]) continue;
    reported.push_back(b);
    first.push_back(count);
    count += static_cast<std::size_t>(problem.block_size(b));
  }
  result.parameters.resize(count);
  const auto blocks = static_cast<std::int64_t>(reported.size());
#pragma omp parallel for schedule(dynamic, 256)
  for (std::int64_t k = 0; k < blocks; ++k) {
    const lsq::BlockId b = reported[k];
    fill_block_parameters(problem, result.block, covariance, given, sigma0, b, !photo_or_point[b],
                          result.parameters.data() + first[k]);
  }
  std::vector<lsq::BlockId> auxiliary;
  for (const lsq::BlockId b : reported)
    if (!photo_or_point[b] && !problem.is_block_fixed(b)) auxiliary.push_back(b);

  // Auxiliary cofactor matrix over the non-fixed components (complete: the
  // auxiliary blocks keep joint cofactors, problem_builder), and correlations.
  struct Component {
    lsq::BlockId block;
    int component;
  };
  std::vector<Component> components;
  for (const lsq::BlockId b : auxiliary)
    for (int c = 0; c < problem.block_size(b); ++c)
      if (problem.state(b, c) != lsq::ComponentState::fixed) {
        components.push_back({b, c});
        result.auxiliary_names.push_back(problem.component_name(b, c));
      }
  const auto n = static_cast<Eigen::Index>(components.size());
  result.auxiliary_cofactors = Eigen::MatrixXd::Constant(n, n, kNaN);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = i; j < n; ++j) {
      const auto& a = components[i];
      const auto& b = components[j];
      if (!covariance.has_cofactor(a.block, b.block)) continue;
      const double q = covariance.cofactor(a.block, b.block)(a.component, b.component);
      result.auxiliary_cofactors(i, j) = result.auxiliary_cofactors(j, i) = q;
    }
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = i + 1; j < n; ++j) {
      const double q = result.auxiliary_cofactors(i, j);
      const double qi = result.auxiliary_cofactors(i, i), qj = result.auxiliary_cofactors(j, j);
      if (!std::isfinite(q) || qi <= 0 || qj <= 0) continue;
      const double rho = q / std::sqrt(qi * qj);
      if (std::abs(rho) >= kCorrelationThreshold)
        result.correlations.push_back({result.auxiliary_names[i], result.auxiliary_names[j], rho});
    }
}

// F-test per auxiliary block with free or weighted components: H0 "the
// block keeps its given value" (`given` holds the values before the solve).
void fill_block_tests(const lsq::Problem& problem, const Eigen::VectorXd& given, double sigma0,
                      AdjustmentResult& result) {
  std::vector<lsq::BlockId> blocks;
  std::vector<std::vector<Eigen::Index>> rows;  // into auxiliary_names
  std::vector<std::vector<int>> components;
  for (lsq::BlockId b = 0; b < problem.block_count(); ++b) {
    std::vector<Eigen::Index> in_matrix;
    std::vector<int> in_block;
    for (int c = 0; c < problem.block_size(b); ++c) {
      const auto it = std::find(result.auxiliary_names.begin(), result.auxiliary_names.end(),
                                problem.component_name(b, c));
      if (it == result.auxiliary_names.end()) continue;
      in_matrix.push_back(it - result.auxiliary_names.begin());
      in_block.push_back(c);
    }
    if (in_matrix.empty()) continue;
    blocks.push_back(b);
    rows.push_back(std::move(in_matrix));
    components.push_back(std::move(in_block));
  }
  for (size_t k = 0; k < blocks.size(); ++k) {
    const auto h = static_cast<Eigen::Index>(rows[k].size());
    Eigen::MatrixXd q(h, h);
    Eigen::VectorXd x(h), w(h);
    TestResult test;
    for (Eigen::Index i = 0; i < h; ++i) {
      for (Eigen::Index j = 0; j < h; ++j)
        q(i, j) = result.auxiliary_cofactors(rows[k][i], rows[k][j]);
      const int c = components[k][i];
      x(i) = problem.values(blocks[k])[c];
      w(i) = given(problem.offset(blocks[k]) + c);
      test.parameters.push_back(problem.component_name(blocks[k], c));
    }
    if (!q.allFinite()) continue;
    test.hypothesis = problem.block_name(blocks[k]) + " keeps its given value";
    test.test = lsq::f_test(Eigen::MatrixXd::Identity(h, h), w, x, q, sigma0,
                            static_cast<double>(result.summary.redundancy), result.settings.alpha);
    result.tests.push_back(std::move(test));
  }
}

// Observation i's record; the records are independent of each other, so
// they fill in parallel.
void fill_observation(const models::BlockProblem& built, const models::Block& block,
                      const lsq::Reliability& r, const std::vector<double>& weight,
                      lsq::ObservationId i, ObservationResult& observation) {
  const lsq::Problem& problem = built.problem;
  const auto& record = problem.observation(i);
  observation.kind = built.source[i].kind;
  observation.index = built.source[i].index;
  observation.group = record.group;
  describe_source(block, built.source[i], observation.photo, observation.point);
  observation.components = describe(observation.kind).observed(block, observation.index);
  const auto covariance = problem.covariance(i);
  const double factor = problem.variance_factor(record.group);
  const int m = problem.residual_size(i);
  const auto rows = [&](const auto& all, ObservationRows<double>& out) {
    const auto* first = all.data() + r.first[i];
    out.assign(first, first + m);
  };
  rows(r.residual, observation.residual);
  observation.sigma.resize(m);
  for (int c = 0; c < m; ++c) observation.sigma[c] = std::sqrt(covariance(c, c) * factor);
  rows(r.redundancy, observation.redundancy);
  rows(r.w, observation.w);
  rows(r.tau, observation.tau);
  rows(r.mdb, observation.mdb);
  rows(r.external, observation.external);
  observation.block_test = r.block_test[i];
  observation.rejected = !record.active;
  observation.weight = weight[i];
}

void fill_observations(const models::BlockProblem& built, const models::Block& block,
                       const lsq::Reliability& r, const std::vector<double>& weight,
                       AdjustmentResult& result) {
  const std::size_t first = result.observations.size();
  const std::int64_t count = built.problem.observation_count();
  result.observations.resize(first + static_cast<std::size_t>(count));
#pragma omp parallel for schedule(dynamic, 1024)
  for (std::int64_t i = 0; i < count; ++i)
    fill_observation(built, block, r, weight, static_cast<lsq::ObservationId>(i),
                     result.observations[first + static_cast<std::size_t>(i)]);
}

// RMS per component of the full set of the group's kind (a gps group may mix
// full, planimetric and height-only observations).
void fill_groups(const lsq::Problem& problem, const std::vector<lsq::GroupStatistics>& statistics,
                 const AdjustmentResult& adjusted, std::vector<GroupResult>& groups) {
  std::vector<std::vector<double>> sum_squares(statistics.size());
  std::vector<std::vector<std::int64_t>> counts(statistics.size());
  for (lsq::ObservationId i = 0; i < problem.observation_count(); ++i) {
    const auto& record = problem.observation(i);
    if (!record.active) continue;
    const ObservationResult& observation = adjusted.observations[i];
    const auto full = static_cast<size_t>(describe(observation.kind).full_size(adjusted.block));
    auto& sums = sum_squares[record.group];
    auto& count = counts[record.group];
    sums.resize(full, 0.0);
    count.resize(full, 0);
    for (size_t c = 0; c < observation.residual.size(); ++c) {
      const auto component = static_cast<size_t>(observation.components[c]);
      sums[component] += observation.residual[c] * observation.residual[c];
      ++count[component];
    }
  }
  for (size_t g = 0; g < statistics.size(); ++g) {
    GroupResult group;
    group.name = statistics[g].name;
    group.count = statistics[g].count;
    group.redundancy = statistics[g].redundancy;
    group.variance_factor = statistics[g].variance_factor;
    group.estimated_factor = statistics[g].estimated_factor;
    const auto& kept = adjusted.variance_components.kept;
    group.factor_kept = std::find(kept.begin(), kept.end(), group.name) != kept.end();
    for (size_t c = 0; c < sum_squares[g].size(); ++c)
      group.rms.push_back(counts[g][c] > 0 ? std::sqrt(sum_squares[g][c] / counts[g][c]) : kNaN);
    groups.push_back(std::move(group));
  }
}

void fill_checkpoints(const models::BlockProblem& built, AdjustmentResult& result) {
  models::store_estimates(built, result.block);
  for (const PointDifference& difference : intersect_check_points(result.block)) {
    CheckpointResult checkpoint;
    checkpoint.point = result.block.points[difference.point].id;
    checkpoint.rays = difference.rays;
    checkpoint.failure = difference.failure;
    checkpoint.difference =
        difference.difference_m ? *difference.difference_m : Eigen::Vector3d::Constant(kNaN);
    result.checkpoints.push_back(std::move(checkpoint));
  }
}

void fill_counts(const models::Block& block, AdjustmentResult& result) {
  result.title = block.title;
  result.frame = block.frame;
  result.photos = static_cast<std::int64_t>(block.photos.size());
  for (const auto& point : block.points) {
    if (point.kind == models::PointKind::tie) ++result.points;
    if (point.kind == models::PointKind::control) ++result.control_points;
    if (point.kind == models::PointKind::check) ++result.check_points;
  }
  for (const auto& image : block.images) {
    const bool check =
        image.point >= 0 &&
        block.points[static_cast<std::size_t>(image.point)].kind == models::PointKind::check;
    ++(check ? result.check_point_rays : result.image_observations);
  }
  result.gps_observations = static_cast<std::int64_t>(block.gps.size());
  result.imu_observations = static_cast<std::int64_t>(block.imu.size());
}

}  // namespace alidade::models
