// An adjustment whose every solve is followed by the assessment of its
// estimates: the cofactors (lsq/covariance.hpp), the reliability of every
// observation and the statistics of every group (lsq/statistics.hpp). The
// procedures of lsq/procedures change the problem's weights, variance
// factors or active observations, re-solve through it and read the quality
// of the latest solve.
//
// A solve that does not converge is not assessed. Neither is one whose
// cofactors are not available (CofactorsUnavailable, e.g. a rejected
// observation that cannot be tested as a prediction): the summary solve()
// returns then has termination invalid_state and the message "cofactors not
// available: " followed by the reason. In both cases assessed() is false
// until a later solve is assessed. Every other failure propagates.
//
// An observer (observe()) is told when each step of a solve starts and ends,
// with the step's wall-clock seconds at its end: the solve, the cofactors,
// the reliability (with the group statistics).
#pragma once

#include "alidade/lsq/adjustment.hpp"
#include "alidade/lsq/covariance.hpp"
#include "alidade/lsq/problem.hpp"
#include "alidade/lsq/solver.hpp"
#include "alidade/lsq/statistics.hpp"

#include <functional>
#include <optional>
#include <vector>

namespace alidade::lsq {

// The quality of one solve.
struct Quality {
  Covariance covariance;
  Reliability reliability;
  std::vector<GroupStatistics> groups;  // by GroupId
};

enum class AssessmentStep { solve, cofactors, reliability };

// "solve", "cofactors", "reliability".
const char* assessment_step_name(AssessmentStep step);

// step, finished (false: it starts), seconds (when finished).
using AssessmentObserver = std::function<void(AssessmentStep, bool, double)>;

class AssessedAdjustment {
 public:
  // `settings` are the tests' (alpha0 and beta of the reliability, w_critical of data snooping).
  AssessedAdjustment(Problem& problem, SolverOptions options, const TestSettings& settings);

  // Solves from the problem's current values and assesses the estimates (see above).
  SolverSummary solve();

  // Replaces the observer of the steps of every later solve (empty: none).
  void observe(AssessmentObserver observer) { observer_ = std::move(observer); }

  bool assessed() const { return quality_.has_value(); }
  // The quality of the latest solve; throws std::logic_error unless assessed().
  const Quality& quality() const;

  // Adjustment::release_structure: no solve follows; the quality is kept.
  void release_structure() { adjustment_.release_structure(); }

  Problem& problem() { return problem_; }
  const Problem& problem() const { return problem_; }
  const TestSettings& settings() const { return settings_; }

 private:
  Problem& problem_;
  Adjustment adjustment_;
  TestSettings settings_;
  std::optional<Quality> quality_;
  AssessmentObserver observer_;

  // Runs `work` as `step`, telling the observer.
  template <class Work>
  auto timed(AssessmentStep step, Work&& work);
};

}  // namespace alidade::lsq
