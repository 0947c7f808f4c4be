// Report section: the a priori standard deviations in use per group and
// their source (models/pipeline/a_priori_sigmas.hpp), in the natural unit of
// the group's kind (models/observations/observation_kind.hpp).
#include "io/report/report_sections.hpp"

#include "models/observations/observation_kind.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string_view>

namespace alidade::io::report {

namespace {

// "3.60 um", or "3.00-5.00 um" when the group's observations differ.
std::string sigma_range(const models::ObservationKindInfo& kind, double smallest, double largest) {
  if (std::isnan(smallest)) return "-";
  const int decimals = kind.unit.name == std::string_view("m") ? 3 : 2;
  const double lo = kind.unit.from_si(smallest), hi = kind.unit.from_si(largest);
  if (smallest == largest) return fmt::format("{:.{}f} {}", lo, decimals, kind.unit.name);
  return fmt::format("{:.{}f}-{:.{}f} {}", lo, decimals, hi, decimals, kind.unit.name);
}

}  // namespace

void write_a_priori_sigmas(const models::AdjustmentResult& r, std::ostream& out) {
  if (r.a_priori_sigmas.empty()) return;
  heading(out, "A priori standard deviations");
  for (const auto& group : r.a_priori_sigmas) {
    const models::ObservationKindInfo& kind = models::describe_group(group.group);
    std::string line = fmt::format("{:<20} {:>8} obs.", group.group, group.observations);
    for (std::size_t c = 0; c < group.smallest.size(); ++c)
      line += fmt::format("  {} {}", kind.component_name(static_cast<int>(c)),
                          sigma_range(kind, group.smallest[c], group.largest[c]));
    write_line(out, line);
    out << fmt::format("{:<20} variance factor {:.4f}; source: {}\n", "", group.variance_factor,
                       group.source);
  }
  out << "Sigmas before the group's variance factor; in the adjustment each is multiplied by\n"
         "the square root of the factor.\n";
}

}  // namespace alidade::io::report
