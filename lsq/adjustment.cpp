// Gauss-Newton with Levenberg-Marquardt fallback; see solver.hpp for the
// stopping rules and adjustment.hpp for the structure reuse.
#include "lsq/adjustment.hpp"

#include "lsq/linearized_system.hpp"
#include "lsq/rank_deficiency.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>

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

std::string join(const std::vector<std::string>& names, size_t limit) {
  std::string text;
  for (size_t k = 0; k < names.size() && k < limit; ++k) text += (k ? ", " : "") + names[k];
  if (names.size() > limit) text += ", ... (" + std::to_string(names.size() - limit) + " more)";
  return text;
}

}  // namespace

std::string SolverOptions::validate() const {
  if (max_iterations < 1) return "max_iterations must be at least 1";
  if (!(correction_tolerance > 0)) return "correction_tolerance must be positive";
  if (!(cost_tolerance > 0)) return "cost_tolerance must be positive";
  if (!(rank_tolerance > 0 && rank_tolerance < 1)) return "rank_tolerance must lie in (0, 1)";
  if (!(initial_lambda > 0)) return "initial_lambda must be positive";
  if (threads < 0) return "threads must be 0 (all) or positive";
  if (dense_unknown_limit < 0) return "dense_unknown_limit must not be negative";
  return {};
}

double weighted_square_sum(const Problem& problem, const double* values) {
  double sum = 0;
  bool defined = true;
  const auto n = problem.observation_count();
#pragma omp parallel reduction(+ : sum) reduction(&& : defined)
  {
    std::vector<double> r(16), e(16);
#pragma omp for schedule(dynamic, 256)
    for (ObservationId i = 0; i < n; ++i) {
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
      sum += ev.squaredNorm() / problem.variance_factor(record.group);
    }
  }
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

Adjustment::Adjustment(Problem& problem, SolverOptions options)
    : problem_(problem), options_(std::move(options)) {
  if (options_.validate().empty()) system_ = make_linearized_system(problem_, options_);
}

Adjustment::~Adjustment() = default;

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
  summary.linear_solver = system_->path;
  summary.observations = problem_.observation_component_count();
  summary.unknowns = problem_.unknown_count();
  summary.redundancy = summary.observations - summary.unknowns;

  NormalEquations& ne = system_->equations;
  LinearSolver& solver = *system_->solver;
  auto x = problem_.all_values();
  double cost = weighted_square_sum(problem_);
  summary.initial_vtpv = cost;
  auto finish = [&](Termination termination, std::string message) {
    summary.termination = termination;
    summary.message = std::move(message);
    summary.final_vtpv = cost;
    summary.sigma0 = summary.redundancy > 0 && std::isfinite(cost)
                         ? std::sqrt(cost / static_cast<double>(summary.redundancy))
                         : 0.0;
    summary.seconds = seconds_since(start);
    return summary;
  };
  if (!std::isfinite(cost))
    return finish(Termination::invalid_state,
                  "an observation model is undefined at the initial values");
  if (summary.unknowns == 0)
    return finish(Termination::converged, "no unknowns: nothing to adjust");
  if (summary.redundancy < 0)
    return finish(Termination::rank_deficient,
                  "fewer observations (" + std::to_string(summary.observations) +
                      ") than unknowns (" + std::to_string(summary.unknowns) + ")");

  double lambda = 0;
  Eigen::VectorXd trial(x.size());
  for (int iteration = 1; iteration <= options_.max_iterations; ++iteration) {
    const auto t0 = Clock::now();
    IterationInfo info;
    info.iteration = iteration;
    info.lambda = lambda;
    if (!ne.assemble(problem_, lambda))
      return finish(Termination::invalid_state, "an observation model became undefined");
    if (lambda == 0 && !ne.undetermined_points().empty()) {
      for (int p : ne.undetermined_points())
        summary.undetermined_parameters.push_back(problem_.block_name(ne.point_block(p)));
      return finish(Termination::rank_deficient,
                    "undetermined points (seen in too few photos, or rays nearly parallel): " +
                        join(summary.undetermined_parameters, 20));
    }
    bool factored = solver.factorize(ne.reduced_matrix());
    if (lambda == 0) {
      if (auto unobserved = unobserved_components(problem_, ne); !unobserved.empty()) {
        summary.undetermined_parameters = unobserved;
        return finish(Termination::rank_deficient,
                      "parameters no observation or prior determines: " + join(unobserved, 24));
      }
      // A singular matrix may fail to factor; a tiny diagonal shift then
      // gives a factor that still exposes the null space.
      const BlockSparseMatrix& S = ne.reduced_matrix();
      if (!factored && !solver.factorize(shifted_diagonal(S, 0.01 * options_.rank_tolerance)))
        return finish(Termination::rank_deficient,
                      "the normal equations are not positive definite");
      const auto basis = null_space(S, solver, options_.rank_tolerance);
      if (!basis.empty()) {
        std::vector<std::string> names;
        for (const auto& direction : basis)
          for (auto& name : involved_names(problem_, ne, direction))
            if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
        summary.undetermined_parameters = names;
        return finish(Termination::rank_deficient,
                      "the normal equations are singular: " + std::to_string(basis.size()) +
                          " undetermined direction(s) (no datum, or a parameter no observation "
                          "determines); involved: " +
                          join(names, 24));
      }
      if (!factored)
        return finish(Termination::rank_deficient,
                      "the normal equations are not positive definite");
    }
    if (factored) {
      Eigen::VectorXd dx_reduced = ne.reduced_rhs();
      solver.solve(dx_reduced);
      const Eigen::VectorXd dx = ne.back_substitute(problem_, lambda, dx_reduced);
      info.max_correction_ratio = (dx.array().abs() * ne.diagonal().array().sqrt()).maxCoeff();
      trial = x + dx;
      info.vtpv = weighted_square_sum(problem_, trial.data());
    } else {
      info.vtpv = std::numeric_limits<double>::infinity();
    }
    const double change = cost - info.vtpv;
    const bool settled = std::abs(change) <= options_.cost_tolerance * cost;
    const bool small_step = info.max_correction_ratio < options_.correction_tolerance;
    // A change within rounding of v^T P v (relative 1e-12) is no increase.
    const bool no_increase = change >= -1e-12 * cost;
    info.accepted = std::isfinite(info.vtpv) && (no_increase || (settled && small_step));
    if (info.accepted) {
      x = trial;
      cost = info.vtpv;
    }
    info.sigma0 = summary.redundancy > 0 ? std::sqrt(cost / summary.redundancy) : 0.0;
    info.seconds = seconds_since(t0);
    summary.iterations = iteration;
    summary.log.push_back(info);
    if (options_.on_iteration) options_.on_iteration(info);

    if (info.accepted) {
      if (lambda == 0 && small_step && settled) return finish(Termination::converged, "converged");
      // Damping is relaxed after success and dropped once it no longer matters.
      lambda = lambda / 10 < 1e-7 ? 0.0 : lambda / 10;
    } else {
      if (!options_.levenberg_marquardt)
        return finish(Termination::no_convergence, "v^T P v increased (Levenberg-Marquardt off)");
      lambda = lambda == 0 ? options_.initial_lambda : lambda * 10;
      if (lambda > 1e16)
        return finish(Termination::no_convergence,
                      "no step reduces v^T P v, even with strong damping");
    }
  }
  return finish(Termination::no_convergence,
                "not converged after " + std::to_string(options_.max_iterations) + " iterations");
}

SolverSummary solve(Problem& problem, const SolverOptions& options) {
  return Adjustment(problem, options).solve();
}

}  // namespace alidade::lsq
