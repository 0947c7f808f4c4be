// Gauss-Newton adjustment with a Levenberg-Marquardt fallback.
//
// Each iteration linearises all active observations at the current state,
// forms the normal equations N dx = -g (N = A^T P A + priors, g = A^T P v),
// eliminates the eliminated (tie-point) blocks by the Schur complement,
// factors the reduced system and back-substitutes. A step is accepted when
// v^T P v does not grow; otherwise damping N + lambda diag(N) is switched on
// (Levenberg-Marquardt) and raised until a step is accepted.
//
// Convergence (on an undamped step): sqrt(dx^T N dx) / sigma0^ is below
// `correction_tolerance`, which bounds every correction by that fraction of
// its a posteriori standard deviation, and the relative change of v^T P v is
// below `cost_tolerance`; or every correction is at the rounding level of
// its parameter; or the decrease the undamped step predicts is below the
// rounding of v^T P v itself (1e-14 relative), the floor of the correction.
// With a positive `function_tolerance`, an accepted step (damped or not)
// that lowers v^T P v by less than that share also ends the iteration; the
// rank check of undamped steps then may not have run (a start damped by
// `start_lambda` checks the rank once the damping is dropped).
// Non-convergence is reported, never hidden.
// A rank-deficient system stops with the names of the undetermined parameters.
#pragma once

#include "alidade/lsq/problem.hpp"

#include <functional>
#include <string>
#include <vector>

namespace alidade::lsq {

enum class LinearSolverType {
  automatic,     // sparse_schur when blocks are eliminated, dense when small, else sparse_plain
  sparse_schur,  // Schur complement of eliminated blocks, sparse Cholesky of the reduced system
  sparse_plain,  // no elimination, sparse Cholesky of the full normal matrix
  dense          // no elimination, dense Cholesky (small problems only)
};

// The numeric sparse Cholesky factorisation S(p, p) = L L^T of the sparse
// paths. Both run on the same symbolic analysis (CHOLMOD's, with the block
// ordering of lsq/detail/cholmod/block_ordering.hpp), so they compute the
// same factor up to the order of the floating-point sums; the dense path
// ignores the choice.
enum class Factorization {
  tree,    // alidade's tree-parallel one: the independent subtrees of the elimination tree on
           // `threads` threads at once, the supernodes above them shared; its own solves
  cholmod  // CHOLMOD's cholmod_factorize and cholmod_solve: one supernode after another,
           // parallel only inside BLAS (on `threads` threads where the BLAS is OpenBLAS)
};

struct IterationInfo {
  int iteration = 0;                // 1-based
  double vtpv = 0;                  // v^T P v after the step (or of the rejected trial)
  double sigma0 = 0;                // sqrt(vtpv / redundancy)
  double max_correction_ratio = 0;  // sqrt(dx^T N dx) / sigma0^: bounds every |dx_i| / sigma_i
  double lambda = 0;                // Levenberg-Marquardt damping used (0: Gauss-Newton)
  bool accepted = false;
  double seconds = 0;                 // wall time of this iteration, of which:
  double assembly_seconds = 0;        // normal equations and Schur complement
  double factorization_seconds = 0;   // numeric Cholesky of the reduced system
  double step_seconds = 0;            // reduced solve and back-substitution
  double evaluation_seconds = 0;      // v^T P v at the trial values
  bool reused_factorization = false;  // a chord step: solved with the previous step's factor
};

struct SolverOptions {
  int max_iterations = 20;             // accepted plus rejected steps
  double correction_tolerance = 1e-4;  // max |dx_i| / sigma_i at convergence
  double cost_tolerance = 1e-8;        // relative change of v^T P v at convergence
  LinearSolverType linear_solver = LinearSolverType::automatic;
  Factorization factorization = Factorization::tree;  // of the sparse paths
  int dense_unknown_limit = 2000;   // automatic picks dense below this many unknowns
  int threads = 0;                  // of assembly and factorisation; 0: all
  double rank_tolerance = 1e-13;    // equilibrated eigenvalue below this: undetermined
  bool levenberg_marquardt = true;  // fallback when a Gauss-Newton step increases v^T P v
  double initial_lambda = 1e-4;     // first damping factor of the fallback
  // Damping of the first step: 0 starts with an undamped Gauss-Newton step
  // (a photogrammetric start from approximations is usually close); a
  // positive value starts as a trust region would, with N + start_lambda
  // diag(N) (1e-4 is Ceres' initial_trust_region_radius 1e4). With a
  // positive function_tolerance as well, damping is kept as a trust region
  // keeps it: it follows the gain ratio and is never switched off by its
  // share, so the iteration ends by the function_tolerance rule.
  double start_lambda = 0;
  // 0: the sigma rule above. Positive: the relative-cost rule instead, as
  // Ceres' function_tolerance: converged when an accepted step, damped or
  // not, lowers v^T P v by less than this share of its value before the step.
  double function_tolerance = 0;
  std::function<void(const IterationInfo&)> on_iteration;  // progress, e.g. a line on stderr

  // Empty when valid, otherwise what is wrong.
  std::string validate() const;
};

enum class Termination {
  converged,
  no_convergence,
  rank_deficient,
  invalid_state,
  invalid_options
};

// "converged", "no_convergence", "rank_deficient", "invalid_state", "invalid_options".
const char* termination_name(Termination termination);

struct SolverSummary {
  Termination termination = Termination::no_convergence;
  std::string message;  // why it stopped, in words
  bool converged() const { return termination == Termination::converged; }
  LinearSolverType linear_solver = LinearSolverType::automatic;  // the path actually used
  std::string ordering;  // fill-reducing ordering and factor size of that path, in words
  int iterations = 0;
  std::vector<IterationInfo> log;
  double initial_vtpv = 0;
  double final_vtpv = 0;
  std::int64_t observations = 0;  // residual components incl. weighted priors
  std::int64_t unknowns = 0;
  std::int64_t redundancy = 0;                       // observations - unknowns
  double sigma0 = 0;                                 // a posteriori, sqrt(vtpv / redundancy)
  std::vector<std::string> undetermined_parameters;  // rank deficiency: the names involved
  double seconds = 0;
};

// Adjusts `problem` in place (its values become the estimates).
SolverSummary solve(Problem& problem, const SolverOptions& options);

// v^T P v of all active observations and priors at the problem's current state;
// +infinity where a model is undefined.
double weighted_square_sum(const Problem& problem);

}  // namespace alidade::lsq
