// Ceres baseline for the BAL comparison: solves the very lsq::Problem that
// `alidade bal` adjusts (io/formats/bal_file.hpp: same blocks, same datum, same
// observations) with Ceres' SPARSE_SCHUR and Levenberg-Marquardt. Each
// observation's residual is alidade's own ObservationModel::evaluate(),
// whitened by the same W, wrapped in a ceres::CostFunction, so both solvers
// minimise identical functions. Points form the first (eliminated) group of
// the Schur ordering; components the datum holds are constant (SubsetManifold).
//
// Stopping rule, the one `alidade bal` applies (docs/command-line.md):
// relative change of the cost below --function-tolerance (Ceres' default
// 1e-6), at most --iterations steps; the gradient and parameter tolerances
// and the initial trust region keep Ceres' defaults.
//
// Usage: ceres_bal PROBLEM.txt[.bz2] [--threads N] [--iterations N]
//                  [--function-tolerance T] [--free]
//   --free: no datum (every parameter free), the setting of Ceres' own bundle_adjuster.
// Prints, like `alidade bal`: initial cost, final cost, iterations, time (of Solve).
#include "alidade/base/memory_policy.hpp"
#include "alidade/io/formats/bal_file.hpp"
#include "alidade/models/input_error.hpp"
#include "ceres_observation_cost.hpp"

#include <ceres/ceres.h>
#include <fmt/core.h>

#include <chrono>
#include <cstring>
#include <string>
#include <vector>

namespace {

using alidade::lsq::BlockId;
using alidade::lsq::ComponentState;
using alidade::lsq::ObservationId;

using alidade::bench::ObservationCost;

}  // namespace

int main(int argc, char** argv) {
  alidade::base::keep_freed_memory();  // the allocation policy of `alidade bal`, for both solvers
  std::string file;
  int threads = 1, iterations = 50;
  double function_tolerance = 1e-6;
  bool free_network = false;
  for (int a = 1; a < argc; ++a) {
    if (!std::strcmp(argv[a], "--threads") && a + 1 < argc) {
      threads = std::stoi(argv[++a]);
    } else if (!std::strcmp(argv[a], "--iterations") && a + 1 < argc) {
      iterations = std::stoi(argv[++a]);
    } else if (!std::strcmp(argv[a], "--function-tolerance") && a + 1 < argc) {
      function_tolerance = std::stod(argv[++a]);
    } else if (!std::strcmp(argv[a], "--free")) {
      free_network = true;
    } else if (file.empty() && argv[a][0] != '-') {
      file = argv[a];
    } else {
      file.clear();
      break;
    }
  }
  if (file.empty()) {
    fmt::print(stderr,
               "usage: {} PROBLEM.txt[.bz2] [--threads N] [--iterations N] "
               "[--function-tolerance T] [--free]\n",
               argv[0]);
    return 2;
  }
  alidade::lsq::Problem problem;
  const auto read_start = std::chrono::steady_clock::now();
  try {
    // The same reader as `alidade bal`, on as many threads.
    problem = alidade::io::make_bal_problem(alidade::io::read_bal_file(file, threads));
  } catch (const alidade::models::InputError& e) {
    fmt::print(stderr, "ERROR: {}\n", e.what());
    return 1;
  }

  const double read_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - read_start).count();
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
    if (free_network) continue;
    std::vector<int> held;
    for (int c = 0; c < problem.block_size(b); ++c)
      if (problem.state(b, c) == ComponentState::fixed) held.push_back(c);
    if (held.size() == size_t(problem.block_size(b)))
      ceres_problem.SetParameterBlockConstant(block_values[b]);
    else if (!held.empty())
      ceres_problem.SetManifold(block_values[b],
                                new ceres::SubsetManifold(problem.block_size(b), held));
  }
  std::vector<double*> touched;
  for (ObservationId i = 0; i < problem.observation_count(); ++i) {
    touched.clear();
    for (BlockId b : problem.observation_blocks(i)) touched.push_back(block_values[b]);
    ceres_problem.AddResidualBlock(new ObservationCost(problem, i), nullptr, touched);
  }

  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_SCHUR;
  options.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  options.linear_solver_ordering.reset(ordering);
  options.num_threads = threads;
  options.max_num_iterations = iterations;
  options.function_tolerance = function_tolerance;
  options.logging_type = ceres::PER_MINIMIZER_ITERATION;
  options.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  const auto start = std::chrono::steady_clock::now();
  ceres::Solve(options, &ceres_problem, &summary);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fmt::print(stderr, "{}\n", summary.BriefReport());
  fmt::print(
      "initial cost: {:.10e}\nfinal cost: {:.10e}\niterations: {}\ntime: {:.3f} s\nread time: "
      "{:.3f} s\n",
      summary.initial_cost, summary.final_cost,
      summary.num_successful_steps + summary.num_unsuccessful_steps, seconds, read_seconds);
  return summary.IsSolutionUsable() ? 0 : 2;
}
