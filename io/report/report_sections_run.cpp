// Report sections about the run (models/pipeline/run_record.hpp): the
// program, its version, the start and the command line at the top; the time
// of every phase, summed per phase over the solves, at the end.
#include "alidade/io/report/report_sections.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <vector>

namespace alidade::io::report {

void write_run_information(const models::AdjustmentResult& r, std::ostream& out) {
  heading(out, "Run");
  const auto& run = r.run;
  out << fmt::format("{:<28}{} {}\n", "program", run.program,
                     run.version.empty() ? "(version not recorded)" : run.version)
      << fmt::format("{:<28}{}\n", "started (UTC)", run.started_utc.empty() ? "-" : run.started_utc)
      << fmt::format("{:<28}{}\n", "command line",
                     run.command_line.empty() ? "-" : run.command_line);
}

namespace {

struct PhaseTotal {
  std::string name;
  int count = 0;
  double seconds = 0;
};

// Phases of the same name summed, in the order of their first appearance.
std::vector<PhaseTotal> phase_totals(const std::vector<models::PhaseTime>& phases) {
  std::vector<PhaseTotal> totals;
  for (const auto& phase : phases) {
    auto it = std::find_if(totals.begin(), totals.end(),
                           [&](const PhaseTotal& t) { return t.name == phase.name; });
    if (it == totals.end()) it = totals.insert(totals.end(), PhaseTotal{phase.name, 0, 0});
    ++it->count;
    it->seconds += phase.seconds;
  }
  return totals;
}

}  // namespace

void write_timing(const models::AdjustmentResult& r, std::ostream& out) {
  if (r.phases.empty()) return;
  heading(out, "Timing");
  out << fmt::format("{:<32} {:>6} {:>10}\n", "phase", "times", "seconds");
  double total = 0;
  for (const auto& phase : phase_totals(r.phases)) {
    out << fmt::format("{:<32} {:>6} {:>10.3f}\n", phase.name, phase.count, phase.seconds);
    total += phase.seconds;
  }
  out << fmt::format("{:<32} {:>6} {:>10.3f}\n", "total", "", total);
  out << "solve, cofactors, reliability: summed over the solves of the iteration log; writing "
         "the outputs\nfollows this report and is timed on stderr.\n";
}

}  // namespace alidade::io::report
