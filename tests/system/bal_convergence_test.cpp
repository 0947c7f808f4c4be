// `alidade bal`'s convergence rule (io/formats/bal_solver_options.hpp,
// docs/command-line.md) on the shared BAL problems: with the relative-cost
// rule of Ceres (function tolerance 1e-6) and the damped start, every
// problem converges (problem-49 used to run into the iteration limit under
// the sigma rule), its first step is accepted (no wasted undamped step
// from a far start), and the final cost agrees with Ceres' final cost on
// the same problem. References: problem-16, the Ceres Solver FAQ's
// published 1.803391e+04 (../shared/data/README.md); problem-21 and
// problem-49, Ceres 2.1 (SPARSE_SCHUR, Levenberg-Marquardt, function
// tolerance 1e-8, bench/ceres_bal.cpp) on the same problem and datum,
// from bench/README.md. Skips with a warning where the data are absent.
#include "alidade/io/formats/bal_file.hpp"
#include "alidade/io/formats/bal_solver_options.hpp"
#include "alidade/lsq/adjustment.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>

namespace {

struct BalReference {
  const char* file;
  double ceres_cost;  // half the sum of squared pixel residuals at Ceres' end
  // |cost / ceres_cost - 1| allowed. A run that stops when an accepted step
  // lowers the cost by less than 1e-6 of it stands within a few such steps
  // of its limit (the decrease shrinks geometrically near the minimum), and
  // both solvers' limits are the same minimum: 1e-5 relative bounds the
  // difference of two such stops. For problem-16 the published value's
  // rounding to 7 digits (5e-3 / 1.8e4 = 2.8e-7) is below that.
  double relative_tolerance;
};

constexpr BalReference kReferences[] = {
    {"problem-16-22106-pre.txt.bz2", 1.803391e+04, 1e-5},
    {"problem-21-11315-pre.txt.bz2", 3.0378635802e+04, 1e-5},
    {"problem-49-7776-pre.txt.bz2", 1.3344245075e+04, 1e-5},
};

}  // namespace

TEST_CASE("bal: the relative-cost rule converges to Ceres' final cost on the BAL problems") {
  const auto dir = std::filesystem::path(ALIDADE_SHARED_DATA_DIR) / "bal";
  if (!std::filesystem::is_directory(dir)) {
    WARN("skipped: " << dir << " is absent");
    return;
  }
  for (const BalReference& reference : kReferences) {
    alidade::lsq::Problem problem =
        alidade::io::make_bal_problem(alidade::io::read_bal_file(dir / reference.file));
    alidade::lsq::SolverOptions options = alidade::io::bal_solver_options();
    options.threads = 2;
    const alidade::lsq::SolverSummary summary = alidade::lsq::solve(problem, options);
    const double cost = summary.final_vtpv / 2;
    INFO(reference.file << ": " << summary.message << ", " << summary.iterations
                        << " iterations, cost " << cost);
    CHECK(summary.converged());
    REQUIRE(!summary.log.empty());
    CHECK(summary.log.front().accepted);
    CHECK(summary.log.front().lambda > 0);
    CHECK(std::abs(cost / reference.ceres_cost - 1) <= reference.relative_tolerance);
  }
}
