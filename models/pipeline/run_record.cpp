// The run record's clock and the sums of its times; see run_record.hpp.
#include "alidade/models/pipeline/run_record.hpp"

#include <algorithm>
#include <ctime>

namespace alidade::models {

std::string utc_now_iso8601() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

PhaseTotals phase_totals(const std::vector<PhaseTime>& phases) {
  PhaseTotals totals;
  for (const PhaseTime& phase : phases) {
    auto it = std::find_if(totals.phases.begin(), totals.phases.end(),
                           [&](const PhaseTotal& t) { return t.name == phase.name; });
    if (it == totals.phases.end())
      it = totals.phases.insert(totals.phases.end(), PhaseTotal{phase.name, 0, 0});
    ++it->count;
    it->seconds += phase.seconds;
  }
  for (const PhaseTotal& total : totals.phases) totals.seconds += total.seconds;
  return totals;
}

IterationTimes iteration_times(const std::vector<lsq::IterationInfo>& log) {
  IterationTimes times;
  for (const lsq::IterationInfo& it : log) {
    times.assembly += it.assembly_seconds;
    times.factorization += it.factorization_seconds;
    times.step += it.step_seconds;
    times.evaluation += it.evaluation_seconds;
  }
  return times;
}

}  // namespace alidade::models
