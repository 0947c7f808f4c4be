// The record of one run of the adjustment: which program ran what, when, and
// where the time went. Filled by the pipeline (solve rounds, phases of the
// adjustment) and by the command that ran it (program, version, start, command
// line, reading the project), with the sums of its times; report.txt and
// result.json render it.
// Times are wall-clock seconds; the start is UTC, ISO 8601.
#pragma once

#include "alidade/lsq/solver.hpp"

#include <string>
#include <vector>

namespace alidade::models {

// One timed phase of the run: "reading the project", "approximations",
// "problem set-up", "result assembly", and per solve of the pipeline its
// steps "solve", "cofactors" and "reliability" with the solve's label in `round`.
struct PhaseTime {
  std::string name;
  std::string round;  // the SolveRound label of a solve's step; empty otherwise
  double seconds = 0;
};

// One solve of the pipeline, in the order of the iteration log
// (lsq::SolverSummary::log): its label, its first entry in the log and how
// many entries (accepted and rejected steps) it added.
struct SolveRound {
  std::string label;  // "initial adjustment", "robust reweighting round 1", ...
  int first_log_entry = 0;
  int log_entries = 0;
};

// The phases of the same name summed, in the order of their first
// appearance, and the sum of those (report.txt's Timing section).
struct PhaseTotal {
  std::string name;
  int count = 0;  // phases of the name
  double seconds = 0;
};
struct PhaseTotals {
  std::vector<PhaseTotal> phases;
  double seconds = 0;
};
PhaseTotals phase_totals(const std::vector<PhaseTime>& phases);

// The iteration log's times (lsq::IterationInfo) summed per part of an
// iteration, over every solve (report.txt's Iterations section).
struct IterationTimes {
  double assembly = 0, factorization = 0, step = 0, evaluation = 0;
};
IterationTimes iteration_times(const std::vector<lsq::IterationInfo>& log);

struct RunInformation {
  std::string program = "alidade";
  std::string version;       // e.g. "0.1.0"; empty when not run from the command line
  std::string started_utc;   // e.g. "2026-12-20T15:52:04Z"
  std::string command_line;  // the command as run, arguments as parsed
};

// The current time, UTC, ISO 8601 to the second ("2026-12-20T15:52:04Z").
std::string utc_now_iso8601();

}  // namespace alidade::models
