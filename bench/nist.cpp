// NIST StRD nonlinear regression benchmark: solves all 27 problems from both
// start points with the same solver options and prints one line per run,
//     PROBLEM START LRE_PARAMS LRE_SD
// (minimum log relative errors against the certified values and standard
// deviations, see nist/nist_runner.hpp), or PROBLEM START REASON for a run
// that did not converge. After the table, comment lines (#) give the
// iterations and the solver's message for every run below the target
// (LRE_PARAMS >= 6 and LRE_SD >= 4), and the last line counts the runs on
// target.
//
// Usage: nist DIR      (DIR holds Misra1a.dat, ..., Bennett5.dat)
#include "alidade/models/input_error.hpp"
#include "alidade/nist/nist_dataset.hpp"
#include "alidade/nist/nist_functions.hpp"
#include "alidade/nist/nist_runner.hpp"

#include <fmt/core.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace {

constexpr double kTargetLreValues = 6;
constexpr double kTargetLreSds = 4;

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    fmt::print(stderr,
               "usage: {} DIR [PROBLEM...]   (the folder of the NIST StRD .dat files; all "
               "problems unless some are named)\n",
               argv[0]);
    return 2;
  }
  std::vector<std::string_view> names(argv + 2, argv + argc);
  const bool verbose = std::getenv("ALIDADE_NIST_VERBOSE") != nullptr;
  if (names.empty()) {
    const auto all = alidade::nist::nist_function_names();
    names.assign(all.begin(), all.end());
  }
  const std::filesystem::path dir = argv[1];
  alidade::lsq::SolverOptions options = alidade::nist::nist_solver_options();
  if (verbose)
    options.on_iteration = [](const alidade::lsq::IterationInfo& info) {
      fmt::print(stderr, "{:6d} vtpv {:.15e} ratio {:.3e} lambda {:.3e} {}\n", info.iteration,
                 info.vtpv, info.max_correction_ratio, info.lambda, info.accepted ? "+" : "-");
    };
  int runs = 0;
  int on_target = 0;
  std::vector<std::string> notes;
  for (std::string_view name : names) {
    alidade::nist::NistDataset dataset;
    try {
      dataset = alidade::nist::read_nist_dataset(dir / (std::string(name) + ".dat"));
    } catch (const alidade::models::InputError& e) {
      fmt::print(stderr, "ERROR: {}\n", e.what());
      return 1;
    }
    for (int start : {1, 2}) {
      const alidade::nist::NistRun run = alidade::nist::run_nist(dataset, start, options);
      ++runs;
      const bool good =
          run.ok() && run.lre_values >= kTargetLreValues && run.lre_sds >= kTargetLreSds;
      on_target += good;
      if (run.ok()) {
        fmt::print("{:<9} {} {:4.1f} {:4.1f}\n", name, start, run.lre_values, run.lre_sds);
      } else {
        fmt::print("{:<9} {} {}\n", name, start, run.failure);
      }
      if (!good) {
        notes.push_back(fmt::format("# {} {}: {} iterations, v^T P v {:.10e} -> {:.10e}: {}", name,
                                    start, run.summary.iterations, run.summary.initial_vtpv,
                                    run.summary.final_vtpv, run.summary.message));
      }
    }
  }
  for (const std::string& note : notes) fmt::print("{}\n", note);
  fmt::print("# {} of {} runs reach LRE_PARAMS >= {} and LRE_SD >= {}\n", on_target, runs,
             kTargetLreValues, kTargetLreSds);
  return 0;
}
