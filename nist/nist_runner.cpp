// NIST StRD runner: build the curve-fit problem, adjust, compute the
// standard deviations from the cofactors, score with LREs.
#include "alidade/nist/nist_runner.hpp"

#include "alidade/lsq/covariance.hpp"
#include "alidade/lsq/problem.hpp"
#include "alidade/nist/curve_fit_observation.hpp"
#include "alidade/nist/nist_functions.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace alidade::nist {
namespace {

constexpr double kMaxLre = 11;

// The termination as one word of the bench table ("no-convergence", ...); empty when converged.
std::string failure_word(lsq::Termination t) {
  if (t == lsq::Termination::converged) return {};
  std::string word = lsq::termination_name(t);
  std::replace(word.begin(), word.end(), '_', '-');
  return word;
}

}  // namespace

double log_relative_error(double estimate, double certified) {
  if (!std::isfinite(estimate)) return 0;
  if (estimate == certified) return kMaxLre;
  const double lre = -std::log10(std::abs(estimate - certified) / std::abs(certified));
  return std::clamp(lre, 0.0, kMaxLre);
}

double min_log_relative_error(std::span<const double> estimates,
                              std::span<const double> certified) {
  assert(estimates.size() == certified.size());
  double lre = kMaxLre;
  for (std::size_t j = 0; j < estimates.size(); ++j) {
    lre = std::min(lre, log_relative_error(estimates[j], certified[j]));
  }
  return lre;
}

lsq::SolverOptions nist_solver_options() {
  lsq::SolverOptions options;
  // The hard start points need hundreds to thousands of Levenberg-Marquardt
  // steps along their curved valleys (MGH09 from start 1 ~200, Bennett5 and
  // MGH10 thousands); each costs microseconds.
  options.max_iterations = 20000;
  // LRE >= 6 asks for |x - c| <= 1e-6 |c|, and for the parameters whose
  // standard deviation is comparable to their value (Nelson b2, Roszman1 b2)
  // that is ~1e-6 of a standard deviation: the engine's default 1e-4 stops
  // at ~5 digits there. Much tighter than 3e-7 the corrections of the
  // ill-conditioned problems (Thurber) stay above the tolerance at the
  // rounding level of their normal equations, and the adjustment never stops.
  options.correction_tolerance = 3e-7;
  // Problems of a few parameters: one thread avoids scheduling overhead.
  options.threads = 1;
  return options;
}

NistRun run_nist(const NistDataset& dataset, int start, const lsq::SolverOptions& options) {
  assert(start == 1 || start == 2);
  const auto function = nist_function(dataset.name);
  assert(function);  // the reader accepts StRD names only
  const int p = dataset.parameter_count();
  const int k = dataset.predictor_count;

  lsq::Problem problem;
  auto names = std::make_shared<std::vector<std::string>>();
  for (int j = 1; j <= p; ++j) names->push_back(std::to_string(j).insert(0, 1, 'b'));
  const lsq::BlockId b = problem.add_block(dataset.name, names, dataset.start(start));
  const lsq::GroupId group = problem.add_group("y");
  const lsq::ModelId model = problem.add_model(std::make_shared<CurveFitObservation>(function));
  const double sigma[] = {1.0};
  std::vector<double> data(k + 1);
  for (int i = 0; i < dataset.observation_count(); ++i) {
    const auto x = dataset.predictors(i);
    std::copy(x.begin(), x.end(), data.begin());
    data[k] = function->response(dataset.y[i]);
    problem.add_observation_sigmas(model, {&b, 1}, data, sigma, group);
  }

  NistRun run;
  run.problem = dataset.name;
  run.start = start;
  run.summary = lsq::solve(problem, options);
  const auto values = problem.values(b);
  run.estimates.assign(values.begin(), values.end());
  run.failure = failure_word(run.summary.termination);
  if (!run.ok()) return run;

  try {
    const Eigen::MatrixXd q = lsq::Covariance(problem, options).cofactor(b, b);
    for (int j = 0; j < p; ++j) run.sds.push_back(run.summary.sigma0 * std::sqrt(q(j, j)));
  } catch (const std::runtime_error&) {
    run.failure = "singular-covariance";
    return run;
  }
  run.lre_values = min_log_relative_error(run.estimates, dataset.certified_values);
  run.lre_sds = min_log_relative_error(run.sds, dataset.certified_sds);
  return run;
}

}  // namespace alidade::nist
