// Adjusts a simulated aerial block with alidade and prints what the
// comparison table needs (bench/run_aerial.sh, bench/README.md "Aerial
// blocks" and "Reliability cost").
//
// Usage: aerial_block SPEC [--threads N] [--reliability] [--factorization tree|cholmod]
//                     [--start-lambda L]
//   SPEC: a spec file of `alidade simulate` (e.g. bench/aerial_2000.spec),
//   simulated in memory (bench/aerial_problem.hpp);
//   --factorization: lsq::SolverOptions::factorization (lsq/solver.hpp),
//   the tree-parallel factorisation (the default) or CHOLMOD's;
//   --start-lambda: lsq::SolverOptions::start_lambda, the damping of the
//   first step (0, `adjust`'s undamped start, by default);
//   --reliability: after the adjustment, the quality assessment of
//   models/pipeline/adjust_block.cpp: cofactors (lsq::Adjustment::covariance, Takahashi
//   selected inverse plus the point blocks), reliability of every
//   observation (redundancy numbers, w and tau tests, MDB, external
//   reliability) and the group statistics, timed on their own.
// The solve is lsq::Adjustment with the solver options `alidade adjust`
// uses. Times are wall clock of the solve alone (simulation and problem
// building are printed apart); cost is v^T P v / 2, as Ceres reports it.
// Exit status 0 converged, 1 bad spec, 2 not converged.
#include "aerial_command_line.hpp"
#include "aerial_problem.hpp"
#include "alidade/base/memory_policy.hpp"
#include "alidade/base/thread_policy.hpp"
#include "alidade/lsq/adjustment.hpp"
#include "alidade/lsq/statistics.hpp"

#include <fmt/core.h>

#include <string>

int main(int argc, char** argv) {
  using namespace alidade;
  base::keep_freed_memory();  // as the alidade command does
  base::set_blas_threads(1);  // likewise
  const auto command_line = bench::parse_aerial_command_line(
      argc, argv, {"--reliability"}, {"--factorization", "--start-lambda"},
      "[--reliability] [--factorization tree|cholmod] "
      "[--start-lambda L]");
  if (!command_line) return 1;
  const std::string factorization_name = command_line->value("--factorization", "tree");
  if (factorization_name != "tree" && factorization_name != "cholmod") {
    fmt::print(stderr, "ERROR: --factorization {}: tree or cholmod\n", factorization_name);
    return 1;
  }
  auto aerial = bench::load_aerial_problem(command_line->spec);
  if (!aerial) return 1;
  lsq::Problem& problem = aerial->built->problem;
  fmt::print("simulate: {:.3f} s\nbuild: {:.3f} s\npeak memory before solve: {:.0f} MiB\n",
             aerial->simulate_seconds, aerial->build_seconds, bench::peak_memory_mib());

  const int threads = base::use_threads(command_line->threads);
  lsq::SolverOptions options = bench::adjust_solver_options(aerial->adjust, threads);
  options.factorization =
      factorization_name == "cholmod" ? lsq::Factorization::cholmod : lsq::Factorization::tree;
  options.start_lambda = std::stod(command_line->value("--start-lambda", "0"));
  options.on_iteration = [](const lsq::IterationInfo& info) {
    fmt::print(stderr,
               "iteration {:3d}  v^T P v {:.10e}  lambda {:.1e}  {}  {:.3f} s  (assembly {:.3f}, "
               "factorisation {:.3f}, step {:.3f}, evaluation {:.3f})\n",
               info.iteration, info.vtpv, info.lambda, info.accepted ? "accepted" : "rejected",
               info.seconds, info.assembly_seconds, info.factorization_seconds, info.step_seconds,
               info.evaluation_seconds);
  };
  const long faults_before = bench::minor_page_faults();
  const auto start = std::chrono::steady_clock::now();
  lsq::Adjustment adjustment(problem, options);
  const double setup_seconds = bench::seconds_since(start);
  const long faults_setup = bench::minor_page_faults();
  const lsq::SolverSummary summary = adjustment.solve();
  const double solve_seconds = bench::seconds_since(start);
  const long faults_solve = bench::minor_page_faults();
  fmt::print("observations: {}\nunknowns: {}\nredundancy: {}\n", summary.observations,
             summary.unknowns, summary.redundancy);
  fmt::print("termination: {} ({})\niterations: {}\n", lsq::termination_name(summary.termination),
             summary.message, summary.iterations);
  fmt::print("initial cost: {:.10e}\nfinal cost: {:.10e}\nsigma0: {:.6f}\n",
             summary.initial_vtpv / 2, summary.final_vtpv / 2, summary.sigma0);
  fmt::print("time: {:.3f} s\n", solve_seconds);
  fmt::print("setup time: {:.3f} s\nordering: {}\n", setup_seconds, summary.ordering);
  double assembly = 0, factorization = 0, step = 0, evaluation = 0;
  int factorizations = 0;
  for (const lsq::IterationInfo& info : summary.log) {
    factorizations += info.reused_factorization ? 0 : 1;
    assembly += info.assembly_seconds;
    factorization += info.factorization_seconds;
    step += info.step_seconds;
    evaluation += info.evaluation_seconds;
  }
  fmt::print(
      "assembly time: {:.3f} s\nfactorisations: {}\nfactorisation time: {:.3f} s\n"
      "step time: {:.3f} s\nevaluation time: {:.3f} s\n",
      assembly, factorizations, factorization, step, evaluation);
  fmt::print("page faults in set-up / iterations: {} / {}\n", faults_setup - faults_before,
             faults_solve - faults_setup);
  fmt::print("peak memory after solve: {:.0f} MiB\n", bench::peak_memory_mib());
  if (!summary.converged()) return 2;

  if (command_line->has("--reliability")) {
    const lsq::TestSettings settings{aerial->adjust.alpha, aerial->adjust.alpha,
                                     aerial->adjust.beta};
    auto t0 = std::chrono::steady_clock::now();
    const lsq::Covariance covariance = adjustment.covariance();
    const double covariance_seconds = bench::seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    const lsq::Reliability r =
        lsq::compute_reliability(problem, covariance, summary.sigma0, settings);
    const auto groups = lsq::group_statistics(problem, r);
    const double reliability_seconds = bench::seconds_since(t0);
    const double total = covariance_seconds + reliability_seconds;
    fmt::print("covariance time: {:.3f} s\nreliability time: {:.3f} s\n", covariance_seconds,
               reliability_seconds);
    fmt::print("quality time: {:.3f} s\nquality / solve: {:.3f}\n", total, total / solve_seconds);
    fmt::print("sum of redundancy numbers: {:.6f} (redundancy {})\n", r.total_redundancy(),
               summary.redundancy);
    for (const auto& group : groups)
      fmt::print("group {}: {} components, redundancy {:.3f}, estimated factor {:.4f}\n",
                 group.name, group.count, group.redundancy, group.estimated_factor);
    fmt::print("peak memory after reliability: {:.0f} MiB\n", bench::peak_memory_mib());
  }
  return 0;
}
