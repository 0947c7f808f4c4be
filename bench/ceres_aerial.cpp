// Ceres baseline of the aerial-block comparison (bench/run_aerial.sh): solves
// the very lsq::Problem that aerial_block adjusts (bench/aerial_problem.hpp:
// the same simulated block, estimates, start values and observations) with
// Ceres' SPARSE_SCHUR and Levenberg-Marquardt.
//
// Every observation's residual is alidade's own ObservationModel::evaluate()
// with its analytic Jacobians (collinearity, GPS with lever arm and drift,
// IMU with boresight and drift, control), whitened as lsq whitens it,
// e = W r / sqrt(group factor), de/dx = W J / sqrt(group factor), wrapped in
// a ceres::CostFunction; a weighted parameter component (a prior) is the
// residual (x - prior) / sigma. Both solvers therefore minimise the same
// v^T P v. Tie points form the first (eliminated) group of the Schur
// ordering; fixed blocks are constant and fixed components of free blocks
// are held by a SubsetManifold.
//
// Stopping rule comparable to alidade's (lsq/solver.hpp): at most the
// block's `iterations` steps, relative change of the cost below the block's
// tolerance (function_tolerance = cost_tolerance, 1e-8 by default); the
// gradient tolerance keeps Ceres' default (1e-10). The parameter tolerance
// is off (1e-16): it compares the step with the norm of all parameters,
// which UTM coordinates of 4.6e6 m make so large that Ceres' default of
// 1e-8 stops it with decimetre corrections still to come (on the 8000-photo
// block at a cost 5e-5 above the minimum).
//
// Usage: ceres_aerial SPEC [--threads N] [--iterative]
//   --iterative: ITERATIVE_SCHUR with the SCHUR_JACOBI preconditioner
//   (conjugate gradients on the reduced camera system, block-Jacobi
//   preconditioned), Ceres' choice for problems too large to factor; the
//   scaling comparison of bench/README.md "Aerial blocks" runs it.
// Prints, like aerial_block: sizes, initial cost, final cost (v^T P v / 2),
// iterations, time (of Solve) and peak memory.
#include "aerial_command_line.hpp"
#include "aerial_problem.hpp"
#include "alidade/base/memory_policy.hpp"
#include "ceres_observation_cost.hpp"

#include <ceres/ceres.h>
#include <fmt/core.h>

#include <cmath>
#include <vector>

namespace {

using alidade::lsq::BlockId;
using alidade::lsq::ComponentState;
using alidade::lsq::ObservationId;

using alidade::bench::ObservationCost;

// A weighted parameter component: e = (x_c - prior) / sigma.
class PriorCost final : public ceres::CostFunction {
 public:
  PriorCost(int block_size, int component, double prior, double sigma)
      : component_(component), prior_(prior), sigma_(sigma) {
    set_num_residuals(1);
    mutable_parameter_block_sizes()->push_back(block_size);
  }

  bool Evaluate(const double* const* parameters, double* residuals,
                double** jacobians) const override {
    residuals[0] = (parameters[0][component_] - prior_) / sigma_;
    if (jacobians && jacobians[0]) {
      for (int c = 0; c < parameter_block_sizes()[0]; ++c) jacobians[0][c] = 0;
      jacobians[0][component_] = 1 / sigma_;
    }
    return true;
  }

 private:
  int component_;
  double prior_, sigma_;
};

}  // namespace

int main(int argc, char** argv) {
  using namespace alidade;
  base::keep_freed_memory();  // the allocation policy of aerial_block, for both solvers
  const auto command_line =
      bench::parse_aerial_command_line(argc, argv, {"--iterative"}, {}, "[--iterative]");
  if (!command_line) return 1;
  const int threads = command_line->threads;
  const bool iterative = command_line->has("--iterative");
  auto aerial = bench::load_aerial_problem(command_line->spec);
  if (!aerial) return 1;
  lsq::Problem& problem = aerial->built->problem;
  fmt::print("simulate: {:.3f} s\nbuild: {:.3f} s\n", aerial->simulate_seconds,
             aerial->build_seconds);

  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  problem_options.manifold_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem ceres_problem(problem_options);
  auto* ordering = new ceres::ParameterBlockOrdering;
  std::vector<double*> block_values(problem.block_count());
  for (BlockId b = 0; b < problem.block_count(); ++b) {
    block_values[b] = problem.values(b).data();
    ceres_problem.AddParameterBlock(block_values[b], problem.block_size(b));
    ordering->AddElementToGroup(block_values[b], problem.is_eliminated(b) ? 0 : 1);
    std::vector<int> held;
    for (int c = 0; c < problem.block_size(b); ++c) {
      const ComponentState state = problem.state(b, c);
      if (state == ComponentState::fixed) held.push_back(c);
      if (state == ComponentState::weighted)
        ceres_problem.AddResidualBlock(
            new PriorCost(problem.block_size(b), c, problem.prior_value(b, c),
                          problem.prior_sigma(b, c)),
            nullptr, block_values[b]);
    }
    if (held.size() == size_t(problem.block_size(b)))
      ceres_problem.SetParameterBlockConstant(block_values[b]);
    else if (!held.empty())
      ceres_problem.SetManifold(block_values[b],
                                new ceres::SubsetManifold(problem.block_size(b), held));
  }
  std::vector<double*> touched;
  for (ObservationId i = 0; i < problem.observation_count(); ++i) {
    if (!problem.observation(i).active) continue;
    touched.clear();
    for (BlockId b : problem.observation_blocks(i)) touched.push_back(block_values[b]);
    ceres_problem.AddResidualBlock(new ObservationCost(problem, i), nullptr, touched);
  }
  fmt::print("observations: {}\nunknowns: {}\n", problem.observation_component_count(),
             problem.unknown_count());

  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_SCHUR;
  if (iterative) {
    options.linear_solver_type = ceres::ITERATIVE_SCHUR;
    options.preconditioner_type = ceres::SCHUR_JACOBI;
  }
  options.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  options.linear_solver_ordering.reset(ordering);
  options.num_threads = threads;
  options.max_num_iterations = aerial->adjust.iterations;
  options.function_tolerance = aerial->adjust.tolerance;
  options.parameter_tolerance = 1e-16;
  options.logging_type = ceres::PER_MINIMIZER_ITERATION;
  options.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  const auto start = std::chrono::steady_clock::now();
  ceres::Solve(options, &ceres_problem, &summary);
  const double seconds = bench::seconds_since(start);
  int linear_solver_iterations = 0;
  for (const ceres::IterationSummary& step : summary.iterations) {
    linear_solver_iterations += step.linear_solver_iterations;
    fmt::print(stderr,
               "iteration {:3d}  cost {:.10e}  {}  radius {:.1e}  linear solver iterations {}  "
               "{:.3f} s\n",
               step.iteration, step.cost, step.step_is_successful ? "accepted" : "rejected",
               step.trust_region_radius, step.linear_solver_iterations,
               step.iteration_time_in_seconds);
  }
  fmt::print(stderr, "{}\n", summary.FullReport());
  fmt::print("termination: {}\niterations: {}\n",
             ceres::TerminationTypeToString(summary.termination_type),
             summary.num_successful_steps + summary.num_unsuccessful_steps);
  fmt::print("linear solver iterations: {}\n", linear_solver_iterations);
  fmt::print("initial cost: {:.10e}\nfinal cost: {:.10e}\n", summary.initial_cost,
             summary.final_cost);
  fmt::print("time: {:.3f} s\npeak memory after solve: {:.0f} MiB\n", seconds,
             bench::peak_memory_mib());
  return summary.IsSolutionUsable() ? 0 : 2;
}
