// The adjustment pipeline (see adjust_block.hpp): the lsq procedures of
// lsq/procedures in the order of the project's adjust record, plus the
// photogrammetric rule on rejections (RayCount) and the records of the result.
#include "alidade/models/pipeline/adjust_block.hpp"
#include "alidade/models/pipeline/free_network_result.hpp"
#include "alidade/models/pipeline/last_state.hpp"
#include "alidade/models/pipeline/map_frame_result.hpp"
#include "alidade/models/pipeline/production_summaries.hpp"
#include "alidade/models/pipeline/progress.hpp"
#include "alidade/models/pipeline/rejection_guard.hpp"
#include "alidade/models/pipeline/result_assembly.hpp"

#include "alidade/lsq/procedures/assessed_adjustment.hpp"
#include "alidade/lsq/procedures/data_snooping.hpp"
#include "alidade/lsq/procedures/robust_reweighting.hpp"
#include "alidade/lsq/procedures/solve_history.hpp"
#include "alidade/lsq/procedures/variance_components.hpp"
#include "alidade/lsq/statistics.hpp"
#include "alidade/models/checks/plausibility.hpp"
#include "alidade/models/checks/result_checks.hpp"
#include "alidade/models/geometry/map_frame_block.hpp"
#include "alidade/models/observations/observation_kind.hpp"
#include "alidade/models/photogrammetry/approximations.hpp"
#include "alidade/models/photogrammetry/direct_georeferencing.hpp"

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace alidade::models {
namespace {

lsq::SolverOptions solver_options(const models::Block& block, const AdjustOptions& options) {
  lsq::SolverOptions solver;
  solver.max_iterations = block.adjust.iterations;
  solver.cost_tolerance = block.adjust.tolerance;
  solver.threads = options.threads;
  solver.factorization = options.factorization;
  solver.on_iteration = options.on_iteration;
  return solver;
}

// The label of the solve under way (SolveRound) and its progress: each solve
// of a stage of the pipeline a round of that stage, its log entries counted,
// its steps timed (lsq::AssessmentStep).
class RoundLabels {
 public:
  RoundLabels(AdjustmentResult& result, Progress& progress)
      : result_(result), progress_(progress) {}

  // The solves from now on belong to `stage`, numbered from 1 when `numbered`.
  void begin_stage(std::string stage, bool numbered) {
    stage_ = std::move(stage);
    numbered_ = numbered;
    solves_ = 0;
  }
  void on_step(lsq::AssessmentStep step, bool finished, double /*seconds*/) {
    if (finished) {
      progress_.finish();
      return;
    }
    if (step == lsq::AssessmentStep::solve) begin_solve();
    progress_.start(lsq::assessment_step_name(step), result_.rounds.back().label);
  }
  void on_log_entry() {
    if (!result_.rounds.empty()) ++result_.rounds.back().log_entries;
  }

 private:
  void begin_solve() {
    ++solves_;
    const int first = result_.rounds.empty() ? 0
                                             : result_.rounds.back().first_log_entry +
                                                   result_.rounds.back().log_entries;
    result_.rounds.push_back(
        {numbered_ ? stage_ + " round " + std::to_string(solves_) : stage_, first, 0});
  }
  AdjustmentResult& result_;
  Progress& progress_;
  std::string stage_ = "initial adjustment";
  bool numbered_ = false;
  int solves_ = 0;
};

// The solver options with every log entry counted in `labels`.
lsq::SolverOptions counted_solver_options(const models::Block& block, const AdjustOptions& options,
                                          RoundLabels& labels) {
  lsq::SolverOptions solver = solver_options(block, options);
  solver.on_iteration = [&labels, forward = options.on_iteration](const lsq::IterationInfo& info) {
    labels.on_log_entry();
    if (forward) forward(info);
  };
  return solver;
}

lsq::TestSettings test_settings(const models::Block& block) {
  lsq::TestSettings settings;
  settings.alpha = block.adjust.alpha;
  settings.alpha0 = block.adjust.alpha;
  settings.beta = block.adjust.beta;
  return settings;
}

// Active rays per point (observations whose kind is a ray to a point:
// ObservationKindInfo::ray). A rejection must leave every point in at
// least 2 photos: one ray does not determine it, and which ray of a 2-ray
// point is wrong cannot be told (both have nearly the same test value).
// Observations of a kind that is not `rejectable` (the calibration prior)
// are tested but never rejected.
class RayCount {
 public:
  RayCount(const models::BlockProblem& built, const models::Block& block)
      : built_(built), block_(block), rays_(block.points.size(), 0) {
    for (lsq::ObservationId i = 0; i < built.problem.observation_count(); ++i)
      if (built.problem.observation(i).active && is_ray(i)) ++rays_[point(i)];
  }
  bool may_reject(lsq::ObservationId i) const {
    if (!describe(built_.source[i].kind).rejectable) return false;
    return !is_ray(i) || rays_[point(i)] > 2;
  }
  void reject(lsq::ObservationId i) {
    if (is_ray(i)) --rays_[point(i)];
  }
  lsq::RejectionRules rules() {
    return {[this](lsq::ObservationId i) { return may_reject(i); },
            [this](lsq::ObservationId i) { reject(i); }};
  }

 private:
  bool is_ray(lsq::ObservationId i) const { return describe(built_.source[i].kind).ray; }
  int point(lsq::ObservationId i) const {
    const ObservationSource& source = built_.source[i];
    return describe(source.kind).point(block_, source.index);
  }
  const models::BlockProblem& built_;
  const models::Block& block_;
  std::vector<int> rays_;
};

// The weight function of robust=huber|danish with the project's constant
// (lsq's default where the project gives none).
lsq::RobustReweightingOptions robust_options(const models::AdjustSettings& adjust) {
  lsq::RobustReweightingOptions options;
  lsq::RobustSettings& settings = options.weights;
  const bool huber = adjust.robust == models::Robust::huber;
  settings.function = huber ? lsq::RobustFunction::huber : lsq::RobustFunction::danish;
  if (adjust.robust_constant)
    (huber ? settings.huber_k : settings.danish_c) = *adjust.robust_constant;
  return options;
}

// One block's adjustment between the steps of adjust_block.hpp.
struct BlockRun {
  BlockRun(models::BlockProblem& built, AdjustmentResult& result, const AdjustOptions& options,
           Progress& progress)
      : built(built),
        given(result.block),
        result(result),
        labels(result, progress),
        adjustment(built.problem, counted_solver_options(result.block, options, labels),
                   result.settings),
        rays(built, result.block),
        weight(built.problem.observation_count(), 1.0) {
    adjustment.observe([this](lsq::AssessmentStep step, bool finished, double seconds) {
      labels.on_step(step, finished, seconds);
    });
  }
  BlockRun(const BlockRun&) = delete;
  BlockRun& operator=(const BlockRun&) = delete;

  const models::BlockProblem& built;
  const models::Block& given;
  AdjustmentResult& result;
  RoundLabels labels;
  lsq::AssessedAdjustment adjustment;
  RayCount rays;
  lsq::SolveHistory solves;
  std::vector<double> weight;  // the robust weights of the final adjustment (1 without)
};

Rejection rejection_record(const BlockRun& run, const lsq::RejectedObservation& rejected) {
  const models::ObservationSource& source = run.built.source[rejected.observation];
  Rejection rejection{rejected.round, source.kind,      source.index, {}, {},
                      rejected.w,     rejected.critical};
  describe_source(run.given, source, rejection.photo, rejection.point);
  return rejection;
}

void record_rejections(BlockRun& run, const std::vector<lsq::RejectedObservation>& rejected) {
  for (const lsq::RejectedObservation& rejection : rejected)
    run.result.rejections.push_back(rejection_record(run, rejection));
}

// A down-weighted observation with its residuals of the reweighted adjustment.
RobustObservation robust_record(const BlockRun& run, const lsq::RobustReweighting& reweighting,
                                lsq::ObservationId i) {
  const lsq::Reliability& reliability = run.adjustment.quality().reliability;
  const lsq::Problem& problem = run.built.problem;
  RobustObservation observation;
  observation.kind = run.built.source[i].kind;
  observation.index = run.built.source[i].index;
  describe_source(run.given, run.built.source[i], observation.photo, observation.point);
  for (int c = 0; c < problem.residual_size(i); ++c)
    observation.residual.push_back(reliability.residual[reliability.first[i] + c]);
  observation.components = describe(observation.kind).observed(run.given, observation.index);
  observation.test = reweighting.test[i];
  observation.weight = reweighting.weight[i];
  observation.rejected = !problem.observation(i).active;
  return observation;
}

// Step 3, robust=huber|danish; false when a solve was not assessed.
bool reweight(BlockRun& run) {
  const models::AdjustSettings& adjust = run.given.adjust;
  const lsq::RobustReweightingOptions options = robust_options(adjust);
  run.labels.begin_stage("robust reweighting", true);
  lsq::RobustReweighting reweighting = lsq::reweight_robustly(run.adjustment, options);
  run.solves.append(reweighting.solves);
  RobustResult& robust = run.result.robust;
  robust.function = adjust.robust;
  robust.constant = options.weights.constant();
  robust.rounds = reweighting.rounds;
  robust.settled = reweighting.settled;
  robust.largest_change = reweighting.largest_change;
  if (!run.adjustment.assessed()) return false;
  if (adjust.snooping)
    record_rejections(run, lsq::reject_suspects(run.adjustment, reweighting, run.rays.rules()));
  for (const lsq::ObservationId i : lsq::downweighted_observations(reweighting))
    robust.downweighted.push_back(robust_record(run, reweighting, i));
  if (adjust.snooping) {
    robust.weights_in_final = false;
    run.labels.begin_stage("robust: a priori weights restored", false);
    run.solves.append(lsq::restore_a_priori_weights(run.adjustment, reweighting));
  }
  run.weight = reweighting.weight;
  return run.adjustment.assessed();
}

// Step 4, vce=on; false when a solve was not assessed.
bool estimate_variance_factors(BlockRun& run) {
  const lsq::VarianceComponentOptions options;
  run.labels.begin_stage("variance components", true);
  const lsq::VarianceComponents vce = lsq::estimate_variance_components(run.adjustment, options);
  run.solves.append(vce.solves);
  VarianceComponentResult& out = run.result.variance_components;
  out.estimated = true;
  out.rounds = vce.rounds;
  out.settled = vce.settled;
  out.largest_change = vce.largest_change;
  out.minimum_redundancy = options.minimum_redundancy;
  for (const lsq::GroupId g : vce.kept) out.kept.push_back(run.built.problem.group_name(g));
  return run.adjustment.assessed();
}

// Step 5, snooping=on; false when a solve was not assessed.
bool snoop(BlockRun& run) {
  run.labels.begin_stage("data snooping", true);
  const lsq::DataSnooping snooping = lsq::snoop_data(run.adjustment, {}, run.rays.rules());
  run.solves.append(snooping.solves);
  record_rejections(run, snooping.rejections);
  return run.adjustment.assessed();
}

// Step 6, from the last solve and its quality.
void fill_result(BlockRun& run, const Eigen::VectorXd& given_values) {
  AdjustmentResult& result = run.result;
  const lsq::Quality& quality = run.adjustment.quality();
  const double sigma0 = result.summary.sigma0;
  result.global_test =
      lsq::global_test(result.summary.final_vtpv, static_cast<double>(result.summary.redundancy),
                       result.settings.alpha);
  fill_parameters(run.built, quality.covariance, given_values, sigma0, result);
  fill_block_tests(run.built.problem, given_values, sigma0, result);
  fill_observations(run.built, run.given, quality.reliability, run.weight, result);
  fill_groups(run.built.problem, quality.groups, result, result.groups);
  fill_checkpoints(run.built, result);
  fill_production_summaries(run.built, result);
}

// Step 6 (or the last state of a failed run) and the checks of the finished
// adjustment (models/checks/).
void finish_result(BlockRun& run, models::BlockProblem& built, const Eigen::VectorXd& given_values,
                   bool assessed, const AdjustOptions& options, Progress& progress) {
  AdjustmentResult& result = run.result;
  result.summary = run.solves.summary;
  explain_missing_datum(result.block, result.summary);
  run.adjustment.release_structure();  // its memory for the records
  if (assessed) {
    progress.phase("result assembly", [&] {
      express_in_free_network_datum(built, given_values);
      fill_result(run, given_values);
      fill_free_network_parameters(built, solver_options(result.block, options), result);
    });
  } else {
    fill_last_state(built, given_values, result);
  }
  guard_rejections(built, result);
  hint_at_sigma0(result);
  warn_about_groups_without_redundancy(result);
  warn_about_kept_variance_factors(result);
}

// Steps 1 to 6 in the block's own frame.
AdjustmentResult adjust_in_frame(models::Block block, const AdjustOptions& options) {
  if (block.frame.kind == FrameKind::utm && block.frame.utm_model == UtmModel::rigorous) {
    // Adjusted in the Cartesian map frame, reported in UTM (docs/map-frames.md).
    const MapFrame map = block_map_frame(block);
    AdjustmentResult result = adjust_in_frame(cartesian_block(block, map), options);
    utm_result_from_cartesian(map, block, result);
    express_production_summaries_in_utm(result);
    return result;
  }
  AdjustmentResult result;
  result.project = options.project;
  Progress progress(options.on_progress, result.phases);
  progress.phase("approximations", [&] { compute_approximations(block); });
  models::BlockProblem built =
      progress.phase("problem set-up", [&] { return models::build_problem(block); });
  fill_counts(block, result);
  describe_datum(block, built, result);
  result.settings = test_settings(block);
  result.block = std::move(block);
  const models::AdjustSettings& adjust = result.block.adjust;

  const Eigen::VectorXd given_values = built.problem.all_values();
  BlockRun run(built, result, options, progress);
  run.solves.append(run.adjustment.solve());
  const bool assessed =
      run.adjustment.assessed() && (adjust.robust == models::Robust::off || reweight(run)) &&
      (!adjust.vce || estimate_variance_factors(run)) && (!adjust.snooping || snoop(run));
  finish_result(run, built, given_values, assessed, options, progress);
  return result;
}

}  // namespace

AdjustmentResult adjust_block(models::Block block, const AdjustOptions& options) {
  Warnings warnings = check_plausibility(block);
  AdjustmentResult result = adjust_in_frame(std::move(block), options);
  warnings.insert(warnings.end(), result.warnings.begin(), result.warnings.end());
  result.warnings = std::move(warnings);
  result.phase_totals = phase_totals(result.phases);
  result.iteration_times = iteration_times(result.summary.log);
  return result;
}

}  // namespace alidade::models
