// The adjustment pipeline (see adjust_block.hpp).
#include "io/adjust_block.hpp"

#include "io/approximations.hpp"
#include "io/direct_georeferencing.hpp"
#include "io/observation_components.hpp"
#include "lsq/adjustment.hpp"
#include "lsq/covariance.hpp"
#include "lsq/robust_weights.hpp"
#include "lsq/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

namespace alidade::io {
namespace {

constexpr int kMaxVceRounds = 10;
constexpr double kVceRelativeChange = 0.01;
constexpr int kMaxRejections = 1000;
constexpr int kMaxRobustRounds = 30;
constexpr double kRobustWeightChange = 0.01;
constexpr double kCorrelationThreshold = 0.9;
const double kNaN = std::numeric_limits<double>::quiet_NaN();

lsq::SolverOptions solver_options(const models::Block& block, const AdjustOptions& options) {
  lsq::SolverOptions solver;
  solver.max_iterations = block.adjust.iterations;
  solver.cost_tolerance = block.adjust.tolerance;
  solver.threads = options.threads;
  solver.on_iteration = options.on_iteration;
  return solver;
}

lsq::TestSettings test_settings(const models::Block& block) {
  lsq::TestSettings settings;
  settings.alpha = block.adjust.alpha;
  settings.alpha0 = block.adjust.alpha;
  settings.beta = block.adjust.beta;
  return settings;
}

// The solve of one round appended to the running summary: iterations add
// up, the log is concatenated, everything else is the latest solve's.
void append_solve(lsq::SolverSummary& total, const lsq::SolverSummary& solve, bool first) {
  const int iterations = first ? 0 : total.iterations;
  auto log = first ? std::vector<lsq::IterationInfo>{} : total.log;
  const double initial_vtpv = first ? solve.initial_vtpv : total.initial_vtpv;
  const double seconds = first ? 0 : total.seconds;
  total = solve;
  total.iterations += iterations;
  log.insert(log.end(), solve.log.begin(), solve.log.end());
  total.log = std::move(log);
  total.initial_vtpv = initial_vtpv;
  total.seconds += seconds;
}

struct Quality {
  lsq::Covariance covariance;
  lsq::Reliability reliability;
  std::vector<lsq::GroupStatistics> groups;
};

// Rejected observations are tested as predictions, which needs the cofactors
// of every pair of blocks they touch; throws std::runtime_error naming the
// first observation for which lsq::Covariance has none (a rejected image
// observation whose photo and point share no other observation).
void require_prediction_cofactors(const lsq::Problem& problem, const lsq::Covariance& covariance) {
  for (lsq::ObservationId i = 0; i < problem.observation_count(); ++i) {
    if (problem.observation(i).active) continue;
    const auto blocks = problem.observation_blocks(i);
    for (const lsq::BlockId a : blocks)
      for (const lsq::BlockId b : blocks)
        if (!covariance.has_cofactor(a, b))
          throw std::runtime_error("the rejected observation of " + problem.block_name(a) +
                                   " and " + problem.block_name(b) +
                                   " cannot be tested as a prediction (no cofactor block)");
  }
}

Quality assess(const lsq::Adjustment& adjustment, const lsq::Problem& problem, double sigma0,
               const lsq::TestSettings& settings) {
  lsq::Covariance covariance = adjustment.covariance();
  require_prediction_cofactors(problem, covariance);
  lsq::Reliability reliability = compute_reliability(problem, covariance, sigma0, settings);
  auto groups = group_statistics(problem, reliability);
  return {std::move(covariance), std::move(reliability), std::move(groups)};
}

// Per lsq block: whether it is a photo or point block (not auxiliary).
std::vector<bool> photo_or_point_blocks(const models::BlockProblem& built) {
  std::vector<bool> marked(built.problem.block_count(), false);
  for (const lsq::BlockId b : built.photo)
    if (b >= 0) marked[b] = true;
  for (const lsq::BlockId b : built.point)
    if (b >= 0) marked[b] = true;
  return marked;
}

void describe_source(const models::Block& block, const models::ObservationSource& source,
                     std::string& photo, std::string& point) {
  using models::ObservationKind;
  switch (source.kind) {
    case ObservationKind::image:
      photo = block.photos[block.images[source.index].photo].id;
      point = block.points[block.images[source.index].point].id;
      break;
    case ObservationKind::gps:
      photo = block.photos[block.gps[source.index].photo].id;
      break;
    case ObservationKind::imu:
      photo = block.photos[block.imu[source.index].photo].id;
      break;
    case ObservationKind::control:
      point = block.points[source.index].id;
      break;
  }
}

// Active image observations per point. A rejection must leave every point
// in at least 2 photos: one ray does not determine it, and which ray of a
// 2-ray point is wrong cannot be told (both have nearly the same test value).
class RayCount {
 public:
  RayCount(const models::BlockProblem& built, const models::Block& block)
      : built_(built), block_(block), rays_(block.points.size(), 0) {
    for (lsq::ObservationId i = 0; i < built.problem.observation_count(); ++i)
      if (built.problem.observation(i).active && is_image(i)) ++rays_[point(i)];
  }
  bool may_reject(lsq::ObservationId i) const { return !is_image(i) || rays_[point(i)] > 2; }
  void reject(lsq::ObservationId i) {
    if (is_image(i)) --rays_[point(i)];
  }

 private:
  bool is_image(lsq::ObservationId i) const {
    return built_.source[i].kind == models::ObservationKind::image;
  }
  int point(lsq::ObservationId i) const { return block_.images[built_.source[i].index].point; }
  const models::BlockProblem& built_;
  const models::Block& block_;
  std::vector<int> rays_;
};

// Largest |w| over the components of the active observations that may be rejected.
std::optional<std::pair<lsq::ObservationId, double>> largest_w(const lsq::Problem& problem,
                                                               const lsq::Reliability& r,
                                                               const RayCount& rays) {
  std::optional<std::pair<lsq::ObservationId, double>> best;
  for (lsq::ObservationId i = 0; i < problem.observation_count(); ++i) {
    if (!problem.observation(i).active || !rays.may_reject(i)) continue;
    for (int c = 0; c < problem.residual_size(i); ++c) {
      const double w = r.w[r.first[i] + c];
      if (std::isfinite(w) && (!best || std::abs(w) > std::abs(best->second))) best = {{i, w}};
    }
  }
  return best;
}

void fill_parameters(const models::BlockProblem& built, const lsq::Covariance& covariance,
                     double sigma0, AdjustmentResult& result) {
  const lsq::Problem& problem = built.problem;
  std::vector<lsq::BlockId> auxiliary;
  const std::vector<bool> photo_or_point = photo_or_point_blocks(built);
  for (lsq::BlockId b = 0; b < problem.block_count(); ++b) {
    if (!built.reported[b]) continue;
    const bool is_auxiliary = !photo_or_point[b];
    const Eigen::MatrixXd q = covariance.cofactor(b, b);
    const auto values = problem.values(b);
    for (int c = 0; c < problem.block_size(b); ++c) {
      ParameterResult parameter;
      parameter.name = problem.component_name(b, c);
      parameter.value = values[c];
      parameter.auxiliary = is_auxiliary;
      const auto state = problem.state(b, c);
      parameter.state = state == lsq::ComponentState::free       ? "free"
                        : state == lsq::ComponentState::weighted ? "weighted"
                                                                 : "fixed";
      if (state != lsq::ComponentState::fixed) {
        parameter.sigma = sigma0 * std::sqrt(std::max(q(c, c), 0.0));
        if (is_auxiliary && parameter.sigma > 0)
          parameter.t_value = parameter.value / parameter.sigma;
      }
      result.parameters.push_back(std::move(parameter));
    }
    if (is_auxiliary && !problem.is_block_fixed(b)) auxiliary.push_back(b);
  }

  // Auxiliary cofactor matrix over the non-fixed components, and correlations.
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

// The weight function of robust=huber|danish with the project's constant
// (lsq's default where the project gives none).
lsq::RobustSettings robust_settings(const models::AdjustSettings& adjust) {
  lsq::RobustSettings settings;
  const bool huber = adjust.robust == models::Robust::huber;
  settings.function = huber ? lsq::RobustFunction::huber : lsq::RobustFunction::danish;
  if (adjust.robust_constant)
    (huber ? settings.huber_k : settings.danish_c) = *adjust.robust_constant;
  return settings;
}

// Weights from the standardised residuals of the current adjustment (active
// observations; the others keep theirs); returns the largest change.
double next_weights(const lsq::Problem& problem, const lsq::Reliability& reliability,
                    const lsq::RobustSettings& settings, const std::vector<double>& weight,
                    std::vector<double>& next, std::vector<double>& test) {
  double largest_change = 0;
  next = weight;
  for (lsq::ObservationId i = 0; i < problem.observation_count(); ++i) {
    if (!problem.observation(i).active) continue;
    test[i] = lsq::standardised_residual(reliability, i, weight[i]);
    next[i] = lsq::robust_weight(test[i], settings);
    largest_change = std::max(largest_change, std::abs(next[i] - weight[i]));
  }
  return largest_change;
}

// The down-weighted observations (weight < 1), ascending weight; rejected
// ones (reject_suspects) are marked.
std::vector<RobustObservation> downweighted(const models::BlockProblem& built,
                                            const models::Block& block,
                                            const lsq::Reliability& reliability,
                                            const std::vector<double>& weight,
                                            const std::vector<double>& test) {
  std::vector<RobustObservation> out;
  for (lsq::ObservationId i = 0; i < built.problem.observation_count(); ++i) {
    if (!(weight[i] < 1)) continue;
    RobustObservation observation;
    observation.kind = built.source[i].kind;
    observation.index = built.source[i].index;
    describe_source(block, built.source[i], observation.photo, observation.point);
    for (int c = 0; c < built.problem.residual_size(i); ++c)
      observation.residual.push_back(reliability.residual[reliability.first[i] + c]);
    observation.components = observed_components(block, observation.kind, observation.index);
    observation.test = test[i];
    observation.weight = weight[i];
    observation.rejected = !built.problem.observation(i).active;
    out.push_back(std::move(observation));
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const auto& a, const auto& b) { return a.weight < b.weight; });
  return out;
}

// snooping=on after the reweighting: the down-weighted observations with t
// above the w-test's critical value are rejected (round 0), largest t first,
// except where RayCount forbids it.
void reject_suspects(const models::BlockProblem& built, const models::Block& block,
                     lsq::Problem& problem, const std::vector<double>& test,
                     const std::vector<double>& weight, AdjustmentResult& result) {
  const double critical = result.settings.w_critical();
  RayCount rays(built, block);
  std::vector<lsq::ObservationId> suspects;
  for (lsq::ObservationId i = 0; i < problem.observation_count(); ++i)
    if (problem.observation(i).active && weight[i] < 1 && test[i] > critical) suspects.push_back(i);
  std::stable_sort(suspects.begin(), suspects.end(),
                   [&](auto a, auto b) { return test[a] > test[b]; });
  for (const lsq::ObservationId i : suspects) {
    if (!rays.may_reject(i)) continue;
    rays.reject(i);
    const models::ObservationSource& source = built.source[i];
    problem.set_active(i, false);
    Rejection rejection{0, source.kind, source.index, {}, {}, test[i], critical};
    describe_source(block, source, rejection.photo, rejection.point);
    result.rejections.push_back(std::move(rejection));
  }
}

void fill_observations(const models::BlockProblem& built, const models::Block& block,
                       const lsq::Reliability& r, const std::vector<double>& weight,
                       AdjustmentResult& result) {
  const lsq::Problem& problem = built.problem;
  for (lsq::ObservationId i = 0; i < problem.observation_count(); ++i) {
    const auto& record = problem.observation(i);
    ObservationResult observation;
    observation.kind = built.source[i].kind;
    observation.index = built.source[i].index;
    describe_source(block, built.source[i], observation.photo, observation.point);
    observation.components = observed_components(block, observation.kind, observation.index);
    const auto covariance = problem.covariance(i);
    const double factor = problem.variance_factor(record.group);
    for (int c = 0; c < problem.residual_size(i); ++c) {
      const auto k = r.first[i] + c;
      observation.residual.push_back(r.residual[k]);
      observation.sigma.push_back(std::sqrt(covariance(c, c) * factor));
      observation.redundancy.push_back(r.redundancy[k]);
      observation.w.push_back(r.w[k]);
      observation.tau.push_back(r.tau[k]);
      observation.gross_error.push_back(r.gross_error[k]);
      observation.mdb.push_back(r.mdb[k]);
      observation.external.push_back(r.external[k]);
    }
    observation.block_test = r.block_test[i];
    observation.rejected = !record.active;
    observation.weight = weight[i];
    result.observations.push_back(std::move(observation));
  }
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
    const size_t full = observation.kind == models::ObservationKind::image ? 2 : 3;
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
  result.image_observations = static_cast<std::int64_t>(block.images.size());
  result.gps_observations = static_cast<std::int64_t>(block.gps.size());
  result.imu_observations = static_cast<std::int64_t>(block.imu.size());
}

}  // namespace

AdjustmentResult adjust_block(models::Block block, const AdjustOptions& options) {
  AdjustmentResult result;
  result.project = options.project;
  compute_approximations(block);
  models::BlockProblem built = models::build_problem(block);
  fill_counts(block, result);
  result.settings = test_settings(block);
  result.block = std::move(block);
  const models::Block& given = result.block;

  lsq::Problem& problem = built.problem;
  const Eigen::VectorXd given_values = problem.all_values();
  lsq::Adjustment adjustment(problem, solver_options(given, options));
  append_solve(result.summary, adjustment.solve(), true);

  std::optional<Quality> quality;
  const auto assess_or_fail = [&]() -> bool {
    if (!result.summary.converged()) return false;
    try {
      quality.emplace(assess(adjustment, problem, result.summary.sigma0, result.settings));
      return true;
    } catch (const std::exception& error) {
      result.summary.termination = lsq::Termination::invalid_state;
      result.summary.message = std::string("cofactors not available: ") + error.what();
      return false;
    }
  };
  if (!assess_or_fail()) return result;

  std::vector<double> weight(problem.observation_count(), 1.0);
  if (given.adjust.robust != models::Robust::off) {
    const lsq::RobustSettings settings = robust_settings(given.adjust);
    RobustResult& robust = result.robust;
    robust.function = given.adjust.robust;
    robust.constant = settings.constant();
    std::vector<double> next, test(weight.size(), 0.0);
    for (;;) {
      robust.largest_change =
          next_weights(problem, quality->reliability, settings, weight, next, test);
      robust.settled = robust.largest_change < kRobustWeightChange;
      if (robust.settled || robust.rounds == kMaxRobustRounds) break;
      weight = next;
      for (lsq::ObservationId i = 0; i < problem.observation_count(); ++i)
        problem.set_weight_factor(i, weight[i]);
      ++robust.rounds;
      append_solve(result.summary, adjustment.solve(), false);
      if (!assess_or_fail()) return result;
    }
    if (given.adjust.snooping) reject_suspects(built, given, problem, test, weight, result);
    robust.downweighted = downweighted(built, given, quality->reliability, weight, test);
    if (given.adjust.snooping) {
      for (lsq::ObservationId i = 0; i < problem.observation_count(); ++i)
        problem.set_weight_factor(i, 1.0);
      std::fill(weight.begin(), weight.end(), 1.0);
      robust.weights_in_final = false;
      append_solve(result.summary, adjustment.solve(), false);
      if (!assess_or_fail()) return result;
    }
  }

  if (given.adjust.vce) {
    for (int round = 0; round < kMaxVceRounds; ++round) {
      double largest_change = 0;
      for (const auto& group : quality->groups) {
        if (group.redundancy <= 0 || group.count == 0) continue;
        const lsq::GroupId g = static_cast<lsq::GroupId>(&group - quality->groups.data());
        largest_change =
            std::max(largest_change, std::abs(group.estimated_factor / group.variance_factor - 1));
        problem.set_variance_factor(g, group.estimated_factor);
      }
      if (largest_change < kVceRelativeChange) break;
      append_solve(result.summary, adjustment.solve(), false);
      if (!assess_or_fail()) return result;
    }
  }

  if (given.adjust.snooping) {
    const double critical = result.settings.w_critical();
    RayCount rays(built, given);
    for (int round = 1; round <= kMaxRejections; ++round) {
      const auto worst = largest_w(problem, quality->reliability, rays);
      if (!worst || std::abs(worst->second) <= critical) break;
      Rejection rejection;
      rejection.round = round;
      rejection.kind = built.source[worst->first].kind;
      rejection.index = built.source[worst->first].index;
      describe_source(given, built.source[worst->first], rejection.photo, rejection.point);
      rejection.w = worst->second;
      rejection.critical = critical;
      result.rejections.push_back(std::move(rejection));
      problem.set_active(worst->first, false);
      rays.reject(worst->first);
      append_solve(result.summary, adjustment.solve(), false);
      if (!assess_or_fail()) return result;
    }
  }

  const double sigma0 = result.summary.sigma0;
  result.global_test =
      lsq::global_test(result.summary.final_vtpv, static_cast<double>(result.summary.redundancy),
                       result.settings.alpha);
  fill_parameters(built, quality->covariance, sigma0, result);
  fill_block_tests(problem, given_values, sigma0, result);
  fill_observations(built, given, quality->reliability, weight, result);
  fill_groups(problem, quality->groups, result, result.groups);
  fill_checkpoints(built, result);
  return result;
}

}  // namespace alidade::io
