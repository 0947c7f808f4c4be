// Report sections about the run (models/pipeline/run_record.hpp): the
// program, its version, the start and the command line at the top; the time
// of every phase, summed per phase over the solves (the result's
// phase_totals), at the end.
#include "alidade/io/report/report_sections.hpp"

#include <fmt/format.h>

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

void write_timing(const models::AdjustmentResult& r, std::ostream& out) {
  if (r.phases.empty()) return;
  heading(out, "Timing");
  out << fmt::format("{:<32} {:>6} {:>10}\n", "phase", "times", "seconds");
  for (const models::PhaseTotal& phase : r.phase_totals.phases)
    out << fmt::format("{:<32} {:>6} {:>10.3f}\n", phase.name, phase.count, phase.seconds);
  out << fmt::format("{:<32} {:>6} {:>10.3f}\n", "total", "", r.phase_totals.seconds);
  out << "solve, cofactors, reliability: summed over the solves of the iteration log; writing "
         "the outputs\nfollows this report and is timed on stderr.\n";
}

}  // namespace alidade::io::report
