// The report section "Flight data" (docs/results.md): what reading the
// project did beyond its records (models::Block::notes), e.g. the GPS and
// IMU observations interpolated from a trajectory and the photos whose own
// gps or imu records were kept. Nothing is written when there are no notes.
#include "alidade/io/report/report_sections.hpp"

#include <fmt/core.h>

namespace alidade::io::report {

void write_input_notes(const models::AdjustmentResult& r, std::ostream& out) {
  if (r.block.notes.empty()) return;
  heading(out, "Flight data");
  for (const std::string& note : r.block.notes) out << note << '\n';
}

}  // namespace alidade::io::report
