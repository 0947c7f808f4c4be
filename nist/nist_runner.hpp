// Solves one NIST StRD problem from one of its start points and scores the
// result against the certified values.
//
// The problem: one free parameter block b (p components, started at start
// 1 or 2) and one curve-fit observation per data line, residual
// f(x; b) - response(y), a priori sigma 1. After the adjustment
//     sd_j = sigma0 * sqrt(Q_jj),   sigma0 = sqrt(v^T v / (n - p)),
// which is how NIST computes the certified standard deviations.
//
// Agreement is the log relative error LRE = -log10(|x - c| / |c|), the
// number of correct significant digits, clamped to [0, 11] (11 also when
// x == c, 0 when x is not finite); a run's score is the minimum over the
// parameters.
#pragma once

#include "alidade/lsq/solver.hpp"
#include "alidade/nist/nist_dataset.hpp"

#include <span>
#include <string>
#include <vector>

namespace alidade::nist {

struct NistRun {
  std::string problem;
  int start = 1;
  lsq::SolverSummary summary;
  // Empty when the run succeeded; otherwise a one-word reason
  // ("no-convergence", "rank-deficient", "invalid-state", "singular-covariance").
  std::string failure;
  std::vector<double> estimates;  // p values
  std::vector<double> sds;        // p values (empty on failure)
  double lre_values = 0;          // min LRE of the estimates
  double lre_sds = 0;             // min LRE of the standard deviations

  bool ok() const { return failure.empty(); }
};

double log_relative_error(double estimate, double certified);
double min_log_relative_error(std::span<const double> estimates, std::span<const double> certified);

// The solver options used for every problem alike.
lsq::SolverOptions nist_solver_options();

// `start` is 1 or 2.
NistRun run_nist(const NistDataset& dataset, int start, const lsq::SolverOptions& options);

}  // namespace alidade::nist
