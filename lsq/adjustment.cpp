// Gauss-Newton with Levenberg-Marquardt fallback; see solver.hpp for the
// stopping rules and adjustment.hpp for the structure reuse.
#include "alidade/lsq/adjustment.hpp"

#include "alidade/lsq/detail/linearized_system.hpp"
#include "alidade/lsq/detail/rank_deficiency.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace alidade::lsq {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Names of the parameter components that move along a null-space direction:
// those whose scaled share |x_i| sqrt(N_ii) is at least a fifth of the largest.
std::vector<std::string> involved_names(const Problem& problem, const NormalEquations& ne,
                                        const Eigen::VectorXd& null_reduced) {
  const auto& S = ne.reduced_matrix();
  std::vector<std::pair<double, std::string>> shares;
  double largest = 0;
  for (int r = 0; r < ne.reduced_block_count(); ++r) {
    const BlockId b = ne.reduced_block(r);
    for (int c = 0; c < problem.block_size(b); ++c) {
      if (problem.state(b, c) == ComponentState::fixed) continue;
      const double share = std::abs(null_reduced[S.block_start(r) + c]) *
                           std::sqrt(ne.diagonal()[problem.offset(b) + c]);
      largest = std::max(largest, share);
      shares.emplace_back(share, problem.component_name(b, c));
    }
  }
  std::sort(shares.begin(), shares.end(), [](auto& a, auto& b) { return a.first > b.first; });
  std::vector<std::string> names;
  for (auto& [share, name] : shares)
    if (share >= 0.2 * largest && names.size() < 12) names.push_back(name);
  return names;
}

// Free or weighted components of reduced blocks with a zero diagonal in S.
std::vector<std::string> unobserved_components(const Problem& problem, const NormalEquations& ne) {
  std::vector<std::string> names;
  const auto& S = ne.reduced_matrix();
  for (int r = 0; r < ne.reduced_block_count(); ++r) {
    const BlockId b = ne.reduced_block(r);
    for (int c = 0; c < problem.block_size(b); ++c)
      if (problem.state(b, c) != ComponentState::fixed &&
          S.coefficient(S.block_start(r) + c, S.block_start(r) + c) == 0.0)
        names.push_back(problem.component_name(b, c));
  }
  return names;
}

BlockSparseMatrix shifted_diagonal(const BlockSparseMatrix& S, double relative_shift) {
  BlockSparseMatrix shifted = S;
  for (int r = 0; r < shifted.block_count(); ++r) {
    auto D = shifted.block(r, r);
    for (int c = 0; c < D.rows(); ++c) D(c, c) *= 1.0 + relative_shift;
  }
  return shifted;
}

std::string join(const std::vector<std::string>& names, size_t limit);

struct Deficiency {
  bool found = false;
  std::vector<std::string> names;
  std::string message;
};

// Rank check of the undamped system: undetermined eliminated blocks, then the null
// space of the reduced matrix. A matrix that failed to factor is factored
// again with a tiny diagonal shift, which still exposes its null space.
Deficiency find_deficiency(const Problem& problem, const NormalEquations& ne, LinearSolver& solver,
                           bool factored, double rank_tolerance) {
  Deficiency out;
  if (!ne.undetermined_points().empty()) {
    out.found = true;
    for (int p : ne.undetermined_points())
      out.names.push_back(problem.block_name(ne.point_block(p)));
    out.message =
        "undetermined eliminated blocks (their observations are too few or nearly dependent): " +
        join(out.names, 20);
    return out;
  }
  const BlockSparseMatrix& S = ne.reduced_matrix();
  if (!factored && !solver.factorize(shifted_diagonal(S, 0.01 * rank_tolerance))) {
    out.found = true;
    out.message = "the normal equations are not positive definite";
    return out;
  }
  const auto basis = null_space(S, solver, rank_tolerance);
  if (basis.empty()) {
    if (!factored) {
      out.found = true;
      out.message = "the normal equations are not positive definite";
    }
    return out;
  }
  out.found = true;
  for (const auto& direction : basis)
    for (auto& name : involved_names(problem, ne, direction))
      if (std::find(out.names.begin(), out.names.end(), name) == out.names.end())
        out.names.push_back(name);
  out.message = "the normal equations are singular: " + std::to_string(basis.size()) +
                " undetermined direction(s) (no datum, or a parameter no observation "
                "determines); involved: " +
                join(out.names, 24);
  return out;
}

std::string join(const std::vector<std::string>& names, size_t limit) {
  std::string text;
  for (size_t k = 0; k < names.size() && k < limit; ++k) text += (k ? ", " : "") + names[k];
  if (names.size() > limit) text += ", ... (" + std::to_string(names.size() - limit) + " more)";
  return text;
}

}  // namespace

const char* termination_name(Termination termination) {
  switch (termination) {
    case Termination::converged:
      return "converged";
    case Termination::no_convergence:
      return "no_convergence";
    case Termination::rank_deficient:
      return "rank_deficient";
    case Termination::invalid_state:
      return "invalid_state";
    case Termination::invalid_options:
      return "invalid_options";
  }
  return "unknown";
}

std::string SolverOptions::validate() const {
  if (max_iterations < 1) return "max_iterations must be at least 1";
  if (!(correction_tolerance > 0)) return "correction_tolerance must be positive";
  if (!(cost_tolerance > 0)) return "cost_tolerance must be positive";
  if (!(rank_tolerance > 0 && rank_tolerance < 1)) return "rank_tolerance must lie in (0, 1)";
  if (!(initial_lambda > 0)) return "initial_lambda must be positive";
  if (!(start_lambda >= 0)) return "start_lambda must not be negative";
  if (!(function_tolerance >= 0)) return "function_tolerance must not be negative";
  if (threads < 0) return "threads must be 0 (all) or positive";
  if (dense_unknown_limit < 0) return "dense_unknown_limit must not be negative";
  return {};
}

namespace {

// v^T P v of the active observations [begin, end) at `values`, in their
// order; `r` and `e` are scratch. Clears `defined` where a model is undefined.
double chunk_square_sum(const Problem& problem, const double* values, ObservationId begin,
                        ObservationId end, std::vector<double>& r, std::vector<double>& e,
                        bool& defined) {
  double chunk_sum = 0;
  for (ObservationId i = begin; i < end; ++i) {
    const auto& record = problem.observation(i);
    if (!record.active) continue;
    const int m = problem.residual_size(i);
    if (static_cast<int>(r.size()) < m) r.resize(m), e.resize(m);
    if (!problem.evaluate(i, values, r.data(), nullptr)) {
      defined = false;
      continue;
    }
    Eigen::Map<Eigen::VectorXd> ev(e.data(), m);
    ev.noalias() = problem.whitening(i) * Eigen::Map<const Eigen::VectorXd>(r.data(), m);
    chunk_sum += ev.squaredNorm() / problem.variance_factor(record.group);
  }
  return chunk_sum;
}

}  // namespace

double weighted_square_sum(const Problem& problem, const double* values) {
  // Partial sums over fixed chunks of observations, added in chunk order:
  // the result does not depend on the thread count or the scheduling. A
  // single chunk is summed without a thread team: the resections and
  // intersections of models solve thousands of small problems.
  constexpr std::int64_t kChunk = 1024;
  const auto n = problem.observation_count();
  const std::int64_t chunks = (n + kChunk - 1) / kChunk;
  std::vector<double> partial(chunks, 0.0);
  bool defined = true;
  if (chunks == 1) {
    std::vector<double> r(16), e(16);
    partial[0] = chunk_square_sum(problem, values, 0, n, r, e, defined);
  } else if (chunks > 1) {
#pragma omp parallel reduction(&& : defined)
    {
      std::vector<double> r(16), e(16);
#pragma omp for schedule(dynamic, 4)
      for (std::int64_t chunk = 0; chunk < chunks; ++chunk)
        partial[chunk] = chunk_square_sum(problem, values, chunk * kChunk,
                                          std::min(n, (chunk + 1) * kChunk), r, e, defined);
    }
  }
  double sum = 0;
  for (double p : partial) sum += p;
  if (!defined || !std::isfinite(sum)) return std::numeric_limits<double>::infinity();
  for (BlockId b = 0; b < problem.block_count(); ++b)
    for (int c = 0; c < problem.block_size(b); ++c)
      if (problem.state(b, c) == ComponentState::weighted) {
        const double d =
            (values[problem.offset(b) + c] - problem.prior_value(b, c)) / problem.prior_sigma(b, c);
        sum += d * d;
      }
  return sum;
}

double weighted_square_sum(const Problem& problem) {
  return weighted_square_sum(problem, problem.all_values().data());
}

namespace {

// Why the iteration stopped.
struct Stop {
  Termination termination;
  std::string message;
};
// Empty while the iteration goes on.
using Outcome = std::optional<Stop>;

// The correction of one iteration from the factored normal equations.
struct Correction {
  bool usable = false;  // factored, and every component finite
  Eigen::VectorXd dx;   // laid out like Problem::all_values()
  // Decrease of v^T P v the linearised model predicts for the damped step:
  // dx^T b + lambda dx^T D dx (N dx = b - lambda D dx).
  double predicted_decrease = 0;
  double damping_share = 0;  // lambda dx^T D dx / predicted decrease: what damping changes
};

// The trial state x + dx against the current one.
struct Trial {
  double change = 0;  // decrease of v^T P v
  // Below correction_tolerance a posteriori sigmas (IterationInfo::max_correction_ratio).
  bool small_step = false;
  bool at_rounding = false;     // every correction at the rounding level of its parameter
  bool below_rounding = false;  // predicted decrease below the rounding of v^T P v
  bool settled = false;         // |change| within cost_tolerance of v^T P v
  // An accepted step that lowered v^T P v by less than function_tolerance of its value.
  bool function_settled = false;
};

// A step whose predicted decrease is below the rounding of v^T P v
// itself (a sum of many terms, each rounded: ~1e-14 relative) cannot be
// judged by v^T P v; the linear model is exact at that scale.
constexpr double kCostRounding = 1e-14;
// Damping is dropped once its share of the predicted decrease is below this.
constexpr double kNegligibleDampingShare = 1e-3;
// The largest damping tried before no step is found.
constexpr double kLargestLambda = 1e16;

// Gauss-Newton iterations with the Levenberg-Marquardt fallback over the
// values of a problem, on a linearised system built for it; `summary` holds
// the counts of the problem and receives the log.
class Iterations {
 public:
  Iterations(Problem& problem, const SolverOptions& options, LinearizedSystem& system,
             SolverSummary& summary)
      : problem_(problem),
        options_(options),
        system_(system),
        summary_(summary),
        x_(problem.all_values()),
        trial_(x_.size()),
        lambda_(options.start_lambda) {}

  Stop run() {
    cost_ = weighted_square_sum(problem_);
    summary_.initial_vtpv = cost_;
    if (Outcome stop = check_start()) return *stop;
    for (int iteration = 1; iteration <= options_.max_iterations; ++iteration)
      if (Outcome stop = iterate(iteration)) return *stop;
    return {Termination::no_convergence,
            "not converged after " + std::to_string(options_.max_iterations) + " iterations"};
  }

  // v^T P v of the problem's current values.
  double cost() const { return cost_; }

 private:
  Outcome check_start() const {
    if (!std::isfinite(cost_))
      return Stop{Termination::invalid_state,
                  "an observation model is undefined at the initial values"};
    if (summary_.unknowns == 0)
      return Stop{Termination::converged, "no unknowns: nothing to adjust"};
    if (summary_.redundancy < 0)
      return Stop{Termination::rank_deficient,
                  "fewer observations (" + std::to_string(summary_.observations) +
                      ") than unknowns (" + std::to_string(summary_.unknowns) + ")"};
    return std::nullopt;
  }

  // Linearise and factor, check the rank of an undamped system, solve, try
  // the step, then the convergence rule and the damping for the next one.
  Outcome iterate(int iteration) {
    const auto t0 = Clock::now();
    IterationInfo info;
    info.iteration = iteration;
    info.lambda = lambda_;
    const bool chord = factor_reusable_ && lambda_ == 0;
    factor_reusable_ = false;
    info.reused_factorization = chord;
    if (!system_.equations.assemble(problem_, lambda_))
      return Stop{Termination::invalid_state, "an observation model became undefined"};
    info.assembly_seconds = seconds_since(t0);
    const auto factor_start = Clock::now();
    const bool factored = chord || system_.solver->factorize(system_.equations.reduced_matrix());
    info.factorization_seconds = seconds_since(factor_start);
    if (lambda_ == 0 && !chord) {
      const RankCheck rank = check_rank(factored);
      if (rank.stop || rank.damp) return rank.stop;  // damped: the next iteration
    }
    const Correction correction = solve_correction(factored, info);
    const Trial trial = try_step(correction, info);
    record(iteration, t0, chord, correction, info);
    if (Outcome stop = check_convergence(correction, trial, info)) return stop;
    if (chord && !info.accepted) return std::nullopt;  // the same undamped step with a new factor
    return adapt_damping(correction, trial, info);
  }

  // What the rank check of an undamped system decides.
  struct RankCheck {
    Outcome stop;       // a deficiency to report
    bool damp = false;  // a deficiency damped steps may still move away from
  };

  // Undamped checks in a row that found a null space, and the last finding.
  // Such a state may be an accident of the path (two columns that damped
  // steps will separate, an exponent driven to underflow): Levenberg-Marquardt
  // steps continue from it while they still reduce v^T P v, and a deficiency
  // found again after damped steps that no longer do, or at convergence, is
  // reported.
  RankCheck check_rank(bool factored) {
    const NormalEquations& ne = system_.equations;
    if (auto unobserved = unobserved_components(problem_, ne); !unobserved.empty()) {
      summary_.undetermined_parameters = unobserved;
      return {Stop{Termination::rank_deficient,
                   "parameters no observation or prior determines: " + join(unobserved, 24)}};
    }
    Deficiency deficiency =
        find_deficiency(problem_, ne, *system_.solver, factored, options_.rank_tolerance);
    if (!deficiency.found) {
      consecutive_deficient_ = 0;
      return {};
    }
    // Damped steps that lower v^T P v by less than this share (sigma0 by
    // 0.05 %), or by less than this much of one observation's expected share
    // of v^T P v (1, in a priori variance units) when the fit is near exact,
    // only move along the flat directions: the deficiency is real.
    constexpr double kStalledDecrease = 1e-3;
    const bool stalled =
        consecutive_deficient_ > 0 &&
        cost_at_deficiency_ - cost_ <= kStalledDecrease * std::max(cost_at_deficiency_, 1.0);
    last_deficiency_ = deficiency;
    ++consecutive_deficient_;
    cost_at_deficiency_ = cost_;
    if (stalled || !options_.levenberg_marquardt) {
      summary_.undetermined_parameters = deficiency.names;
      return {Stop{Termination::rank_deficient, deficiency.message}};
    }
    lambda_ = options_.initial_lambda;
    return {std::nullopt, true};
  }

  Correction solve_correction(bool factored, IterationInfo& info) const {
    Correction c;
    if (!factored) return c;
    const NormalEquations& ne = system_.equations;
    const auto start = Clock::now();
    Eigen::VectorXd dx_reduced = ne.reduced_rhs();
    system_.solver->solve(dx_reduced);
    double dx_dot_b = 0;
    c.dx = ne.back_substitute(problem_, dx_reduced, &dx_dot_b);
    c.usable = c.dx.allFinite();
    double damping_term = 0;
    for (Eigen::Index i = 0; i < c.dx.size(); ++i)
      damping_term += NormalEquations::damping_weight(ne.diagonal()[i]) * c.dx[i] * c.dx[i];
    c.predicted_decrease = dx_dot_b + lambda_ * damping_term;
    if (c.predicted_decrease > 0) c.damping_share = lambda_ * damping_term / c.predicted_decrease;
    info.step_seconds = seconds_since(start);
    return c;
  }

  // v^T P v at x + dx; the step is taken when accepted.
  Trial try_step(const Correction& c, IterationInfo& info) {
    Trial t;
    if (c.usable) {
      // The correction against the a posteriori sigmas: sqrt(dx^T N dx) / sigma0^
      // bounds |dx_i| / sigma_i for every unknown (Cauchy-Schwarz with Q = N^-1),
      // also along directions where the parameters are strongly correlated.
      // A correction at the rounding level of every parameter always counts as small.
      const double sigma0_now =
          std::max(summary_.redundancy > 0 ? std::sqrt(cost_ / summary_.redundancy) : 1.0, 1e-300);
      info.max_correction_ratio = std::sqrt(std::max(c.predicted_decrease, 0.0)) / sigma0_now;
      t.small_step = info.max_correction_ratio < options_.correction_tolerance;
      t.at_rounding = ((c.dx.array().abs() - 1e-12 * x_.array().abs()) <= 0).all();
      trial_ = x_ + c.dx;
      const auto start = Clock::now();
      info.vtpv = weighted_square_sum(problem_, trial_.data());
      info.evaluation_seconds = seconds_since(start);
    } else {
      info.vtpv = std::numeric_limits<double>::infinity();
    }
    t.change = cost_ - info.vtpv;
    t.settled = std::abs(t.change) <= options_.cost_tolerance * cost_;
    t.below_rounding = c.usable && c.predicted_decrease <= kCostRounding * cost_;
    // A step is accepted when it decreases v^T P v; a small step whose
    // increase is within rounding (relative 1e-12) counts as no increase.
    info.accepted =
        std::isfinite(info.vtpv) &&
        (t.change > 0 || ((t.small_step || t.below_rounding) && t.change >= -1e-12 * cost_));
    t.function_settled = info.accepted && options_.function_tolerance > 0 &&
                         t.change <= options_.function_tolerance * cost_;
    if (info.accepted) {
      x_ = trial_;
      cost_ = info.vtpv;
    }
    return t;
  }

  void record(int iteration, Clock::time_point t0, bool chord, const Correction& c,
              IterationInfo& info) {
    factor_reusable_ = chord_may_follow(chord, c, info);
    info.sigma0 = summary_.redundancy > 0 ? std::sqrt(cost_ / summary_.redundancy) : 0.0;
    info.seconds = seconds_since(t0);
    summary_.iterations = iteration;
    summary_.log.push_back(info);
    if (options_.on_iteration) options_.on_iteration(info);
  }

  // Chord step: an undamped step that follows an accepted undamped step of
  // less than one sigma (max_correction_ratio < 1) solves with that step's
  // factor instead of a new one. The normal matrix has moved by the change
  // of the Jacobian over less than one sigma of every parameter, so the
  // step differs from the Gauss-Newton step by that relative amount of an
  // already small correction; the confirming step of a converged adjustment
  // then costs no factorisation. Only on the sparse Schur path (where the
  // factorisation is a large share of an iteration), never twice in a row,
  // and a chord step that does not decrease v^T P v is taken again with a
  // new factor.
  bool chord_may_follow(bool chord, const Correction& c, const IterationInfo& info) const {
    return system_.path == LinearSolverType::sparse_schur && !chord && c.usable && lambda_ == 0 &&
           info.accepted && consecutive_deficient_ == 0 && info.max_correction_ratio < 1.0;
  }

  Outcome check_convergence(const Correction& c, const Trial& t, const IterationInfo& info) {
    // After a damped step at the rounding level, an undamped step that does
    // not decrease v^T P v shows the iteration has reached the rounding floor.
    // Its change need not be below cost_tolerance: where the residuals are at
    // the rounding level of the observations (NIST Lanczos1, v^T P v 1e-25)
    // v^T P v itself carries only a few digits. The rejected correction must
    // be defined and below one standard deviation, i.e. within the noise of
    // the estimates: a state where a parameter's column vanished (NIST
    // BoxBOD on its plateau b2 -> infinity) proposes an enormous one instead.
    const bool at_floor = rounding_check_ && !info.accepted && std::isfinite(info.vtpv) &&
                          info.max_correction_ratio < 1.0;
    rounding_check_ = false;
    // An undamped step below the rounding of v^T P v is the last one that
    // can change anything: the correction is at its rounding floor (the
    // dense path of an ill-conditioned problem stops there at ~1e-6 sigma).
    const bool at_cost_rounding = t.below_rounding && info.accepted;
    if (t.function_settled) return converged();
    if (!c.usable || lambda_ != 0 ||
        !(t.at_rounding || at_floor || at_cost_rounding || (t.small_step && t.settled)))
      return std::nullopt;
    return converged();
  }

  // Converged, unless the last undamped check found a deficiency.
  Outcome converged() {
    if (consecutive_deficient_ > 0) {
      summary_.undetermined_parameters = last_deficiency_.names;
      return Stop{Termination::rank_deficient, last_deficiency_.message};
    }
    return Stop{Termination::converged, "converged"};
  }

  // Damping follows the gain ratio rho = actual / predicted decrease
  // (Nielsen): relaxed by up to 3 after a good step, raised by a growing
  // factor after a bad one, and dropped once it no longer matters.
  Outcome adapt_damping(const Correction& c, const Trial& t, const IterationInfo& info) {
    if (c.usable && lambda_ > 0 && t.at_rounding) {
      // A damped step at the rounding level may only be short because of the
      // damping: the undamped step decides.
      lambda_ = 0.0;
      rounding_check_ = true;
      return std::nullopt;
    }
    if (info.accepted) {
      relax_damping(c, t);
      return std::nullopt;
    }
    return raise_damping();
  }

  void relax_damping(const Correction& c, const Trial& t) {
    // A step accepted as a rounding-level change (rho <= 0) leaves it as it is.
    const double rho = c.predicted_decrease > 0 ? t.change / c.predicted_decrease : 0.0;
    if (lambda_ > 0 && rho > 0) {
      // Damping is dropped once it no longer shapes the step; along a
      // curved, ill-conditioned valley (Bennett5) that takes a lambda far
      // below any fixed threshold.
      // A damped start under the relative-cost rule keeps its damping, as a
      // trust region does: where the start is far, an undamped step may be
      // far worse than a slightly damped one (BAL problem-21). Under the
      // sigma rule alone, which needs an undamped step, damping is dropped.
      const bool trust_region = options_.start_lambda > 0 && options_.function_tolerance > 0;
      if (!trust_region && c.damping_share < kNegligibleDampingShare) {
        last_lambda_ = lambda_;
        lambda_ = 0.0;
      } else {
        lambda_ *= std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * rho - 1.0, 3));
      }
    }
    // After a deficiency, a few damped steps move the state before the
    // next undamped check.
    constexpr int kDampedStepsBetweenChecks = 3;
    if (consecutive_deficient_ > 0 && ++damped_since_deficiency_ >= kDampedStepsBetweenChecks) {
      lambda_ = 0.0;
      damped_since_deficiency_ = 0;
    }
    lambda_growth_ = 2.0;
  }

  Outcome raise_damping() {
    if (!options_.levenberg_marquardt)
      return Stop{Termination::no_convergence, "v^T P v increased (Levenberg-Marquardt off)"};
    // A failed Gauss-Newton step resumes from the damping that last worked.
    lambda_ = lambda_ == 0 ? (last_lambda_ > 0 ? 2.0 * last_lambda_ : options_.initial_lambda)
                           : lambda_ * lambda_growth_;
    lambda_growth_ *= 2.0;
    if (lambda_ > kLargestLambda)
      return Stop{Termination::no_convergence, "no step reduces v^T P v, even with strong damping"};
    return std::nullopt;
  }

  Problem& problem_;
  const SolverOptions& options_;
  LinearizedSystem& system_;
  SolverSummary& summary_;
  Eigen::Map<Eigen::VectorXd> x_;  // the problem's values: an accepted step moves them
  Eigen::VectorXd trial_;
  double cost_ = 0;  // v^T P v at x_

  double lambda_ = 0;             // damping of the next step (0: Gauss-Newton)
  double lambda_growth_ = 2.0;    // factor of the next raise
  double last_lambda_ = 0;        // the damping in use before it was last dropped
  bool rounding_check_ = false;   // the next undamped step follows a rounding-level damped one
  bool factor_reusable_ = false;  // the next undamped step may be a chord step
  int damped_since_deficiency_ = 0;
  int consecutive_deficient_ = 0;
  double cost_at_deficiency_ = 0;
  Deficiency last_deficiency_;
};

}  // namespace

Adjustment::Adjustment(Problem& problem, SolverOptions options)
    : problem_(problem), options_(std::move(options)) {
  if (options_.validate().empty()) system_ = make_linearized_system(problem_, options_);
}

Adjustment::~Adjustment() = default;

void Adjustment::release_structure() {
  system_.reset();
}

LinearSolverType Adjustment::path() const {
  return system_ ? system_->path : options_.linear_solver;
}

SolverSummary Adjustment::solve() {
  const auto start = Clock::now();
  SolverSummary summary;
  if (const std::string problem_text = options_.validate(); !problem_text.empty()) {
    summary.termination = Termination::invalid_options;
    summary.message = "invalid solver options: " + problem_text;
    return summary;
  }
  if (!system_) throw std::logic_error("adjustment: solve() after release_structure()");
  summary.linear_solver = system_->path;
  summary.ordering = system_->solver->ordering_description();
  summary.observations = problem_.observation_component_count();
  summary.unknowns = problem_.unknown_count();
  summary.redundancy = summary.observations - summary.unknowns;

  Iterations iterations(problem_, options_, *system_, summary);
  Stop stop = iterations.run();
  summary.termination = stop.termination;
  summary.message = std::move(stop.message);
  summary.final_vtpv = iterations.cost();
  summary.sigma0 = summary.redundancy > 0 && std::isfinite(summary.final_vtpv)
                       ? std::sqrt(summary.final_vtpv / static_cast<double>(summary.redundancy))
                       : 0.0;
  summary.seconds = seconds_since(start);
  return summary;
}

SolverSummary solve(Problem& problem, const SolverOptions& options) {
  return Adjustment(problem, options).solve();
}

}  // namespace alidade::lsq
