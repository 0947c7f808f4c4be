// Solve and assess; see assessed_adjustment.hpp.
#include "alidade/lsq/procedures/assessed_adjustment.hpp"

#include <chrono>
#include <stdexcept>
#include <string>
#include <utility>

namespace alidade::lsq {

const char* assessment_step_name(AssessmentStep step) {
  switch (step) {
    case AssessmentStep::solve:
      return "solve";
    case AssessmentStep::cofactors:
      return "cofactors";
    case AssessmentStep::reliability:
      return "reliability";
  }
  return "?";
}

template <class Work>
auto AssessedAdjustment::timed(AssessmentStep step, Work&& work) {
  if (observer_) observer_(step, false, 0);
  const auto start = std::chrono::steady_clock::now();
  auto result = work();
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  if (observer_) observer_(step, true, elapsed.count());
  return result;
}

AssessedAdjustment::AssessedAdjustment(Problem& problem, SolverOptions options,
                                       const TestSettings& settings)
    : problem_(problem), adjustment_(problem, std::move(options)), settings_(settings) {}

SolverSummary AssessedAdjustment::solve() {
  quality_.reset();  // it belongs to the values the solve replaces
  SolverSummary summary = timed(AssessmentStep::solve, [&] { return adjustment_.solve(); });
  if (!summary.converged()) return summary;
  try {
    Covariance covariance =
        timed(AssessmentStep::cofactors, [&] { return adjustment_.covariance(); });
    std::vector<GroupStatistics> groups;
    Reliability reliability = timed(AssessmentStep::reliability, [&] {
      Reliability computed = compute_reliability(problem_, covariance, summary.sigma0, settings_);
      groups = group_statistics(problem_, computed);
      return computed;
    });
    quality_.emplace(Quality{std::move(covariance), std::move(reliability), std::move(groups)});
  } catch (const CofactorsUnavailable& error) {
    summary.termination = Termination::invalid_state;
    summary.message = std::string("cofactors not available: ") + error.what();
  }
  return summary;
}

const Quality& AssessedAdjustment::quality() const {
  if (!quality_) throw std::logic_error("AssessedAdjustment: the latest solve was not assessed");
  return *quality_;
}

}  // namespace alidade::lsq
