// Report section: the residuals of every control and check point
// (models/pipeline/point_residuals.hpp): its ground coordinates in m and the
// image coordinates of each of its rays in um, v = computed - observed.
#include "alidade/io/report/report_sections.hpp"

#include <fmt/format.h>

#include <cmath>

namespace alidade::io::report {

namespace {

std::string metres(double v) {
  return std::isnan(v) ? "-" : fmt::format("{:.3f}", v);
}
std::string microns(double v) {
  return std::isnan(v) ? "-" : fmt::format("{:.2f}", v * 1e6);
}

void write_point(const models::PointResiduals& p, std::ostream& out) {
  const char* kind = p.kind == models::PointKind::check ? "check" : "control";
  out << fmt::format("{:<16} {:<8} {:>10} {:>10} {:>10} {:>6}\n", p.point, kind,
                     metres(p.residual_m.x()), metres(p.residual_m.y()), metres(p.residual_m.z()),
                     p.rays.size());
  for (const auto& ray : p.rays)
    write_line(out, fmt::format("{:<4}{:<20} {:>10} {:>10}  {}", "", ray.photo,
                                microns(ray.residual_m.x()), microns(ray.residual_m.y()),
                                ray.rejected ? "rejected" : ""));
}

}  // namespace

void write_point_residuals(const models::AdjustmentResult& r, std::ostream& out) {
  if (r.point_residuals.empty()) return;
  heading(out, "Control and check points: residuals of coordinates and rays");
  out << fmt::format("{:<16} {:<8} {:>10} {:>10} {:>10} {:>6}\n", "point", "kind", "vX (m)",
                     "vY (m)", "vZ (m)", "rays");
  out << fmt::format("{:<4}{:<20} {:>10} {:>10}\n", "", "photo", "vx (um)", "vy (um)");
  for (const auto& point : r.point_residuals) write_point(point, out);
  out << "v = computed - observed: control points adjusted - given (their rays from the\n"
         "adjustment); check points, not in the adjustment, intersected - given (X Y H as in\n"
         "the check-point table) and their rays at the intersected point; '-': not given or\n"
         "not intersected.\n";
}

}  // namespace alidade::io::report
