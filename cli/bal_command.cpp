// The `bal` sub-command (see bal_command.hpp).
#include "alidade/cli/bal_command.hpp"
#include "alidade/cli/iteration_remark.hpp"
#include "alidade/cli/run_guarded.hpp"
#include "alidade/cli/shared_options.hpp"

#include "alidade/io/formats/bal_file.hpp"
#include "alidade/io/formats/bal_solver_options.hpp"
#include "alidade/lsq/adjustment.hpp"

#include <fmt/core.h>

#include <chrono>
#include <memory>
#include <string>

namespace alidade::cli {
namespace {

struct BalArguments {
  std::string file;
  int threads = 0;
  int iterations = io::bal_solver_options().max_iterations;
  double correction_tolerance = io::bal_solver_options().correction_tolerance;
  double function_tolerance = io::bal_solver_options().function_tolerance;
  double start_lambda = io::bal_solver_options().start_lambda;
  lsq::Factorization factorization = lsq::Factorization::tree;
  bool covariance = false;
};

int run_bal(const BalArguments& arguments) {
  const int threads = thread_count("bal", arguments.threads);
  const auto read_start = std::chrono::steady_clock::now();
  io::BalProblem bal;
  const auto read = [&] {
    bal = io::read_bal_file(arguments.file, threads);
    return kSuccess;
  };
  if (const int status = run_guarded("bal", read); status != kSuccess) return status;
  lsq::Problem problem = io::make_bal_problem(bal);
  const double read_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - read_start).count();
  lsq::SolverOptions options = io::bal_solver_options();
  options.threads = threads;
  options.factorization = arguments.factorization;
  options.max_iterations = arguments.iterations;
  options.correction_tolerance = arguments.correction_tolerance;
  options.function_tolerance = arguments.function_tolerance;
  options.start_lambda = arguments.start_lambda;
  const auto start = std::chrono::steady_clock::now();
  options.on_iteration = [start](const lsq::IterationInfo& info) {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    fmt::print(
        stderr,
        "{:3d}  cost {:.10e}  max |dx|/sigma {:.2e}  lambda {:.1e}  {:6.3f} s  at {:.3f} s{}\n",
        info.iteration, info.vtpv / 2, info.max_correction_ratio, info.lambda, info.seconds,
        elapsed, iteration_remark(info));
  };
  lsq::Adjustment adjustment(problem, options);
  const lsq::SolverSummary summary = adjustment.solve();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fmt::print(
      "initial cost: {:.10e}\nfinal cost: {:.10e}\niterations: {}\ntime: {:.3f} s\nread time: "
      "{:.3f} s\n",
      summary.initial_vtpv / 2, summary.final_vtpv / 2, summary.iterations, seconds, read_seconds);
  if (!summary.converged()) {
    fmt::print(stderr, "alidade bal: {}\n", summary.message);
    return kNotSolved;
  }
  if (arguments.covariance) {
    const auto covariance_start = std::chrono::steady_clock::now();
    const lsq::Covariance covariance = adjustment.covariance();
    fmt::print(
        "covariance time: {:.3f} s\n",
        std::chrono::duration<double>(std::chrono::steady_clock::now() - covariance_start).count());
  }
  return kSuccess;
}

}  // namespace

void add_bal_command(CLI::App& app, Action& action) {
  auto arguments = std::make_shared<BalArguments>();
  CLI::App* command =
      app.add_subcommand("bal", "adjust a Bundle Adjustment in the Large problem (BAL format)");
  command->add_option("problem", arguments->file, "PROBLEM.txt or PROBLEM.txt.bz2")->required();
  command
      ->add_option("--threads", arguments->threads,
                   "threads of the adjustment (0: all processors; at most the processors)")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--iterations", arguments->iterations, "maximum number of iterations")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command
      ->add_option("--correction-tolerance", arguments->correction_tolerance,
                   "convergence: every |correction| below this times its sigma")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command
      ->add_option("--function-tolerance", arguments->function_tolerance,
                   "convergence: an accepted step lowers the cost by less than this share "
                   "(0: only the correction rule)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command
      ->add_option("--start-lambda", arguments->start_lambda,
                   "damping of the first step, times diag(N) (0: undamped Gauss-Newton start)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  add_factorization_option(*command, arguments->factorization);
  command->add_flag("--covariance", arguments->covariance,
                    "after convergence, also compute the cofactors (timed)");
  command->callback([&action, arguments] { action = [arguments] { return run_bal(*arguments); }; });
}

}  // namespace alidade::cli
