// Report section: the a priori standard deviations in use per group and
// their source (models/pipeline/a_priori_sigmas.hpp), in the natural unit of
// the group's kind (models/observations/observation_kind.hpp).
#include "alidade/io/report/display_units.hpp"
#include "alidade/io/report/report_sections.hpp"

#include "alidade/models/observations/observation_kind.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string_view>

namespace alidade::io::report {

namespace {

// "3.60 um", or "3.00-5.00 um" when the group's observations differ.
std::string sigma_range(const models::NaturalUnit& unit, double smallest, double largest) {
  if (std::isnan(smallest)) return "-";
  const int decimals = unit_decimals(unit);
  const std::string lo = in_unit(unit, smallest, decimals);
  const std::string_view name = display_unit(unit).name;
  if (smallest == largest) return fmt::format("{} {}", lo, name);
  return fmt::format("{}-{} {}", lo, in_unit(unit, largest, decimals), name);
}

}  // namespace

void write_a_priori_sigmas(const models::AdjustmentResult& r, std::ostream& out) {
  if (r.a_priori_sigmas.empty()) return;
  heading(out, "A priori standard deviations");
  for (const auto& group : r.a_priori_sigmas) {
    const models::ObservationKindInfo& kind = models::describe_group(group.group);
    std::string line = fmt::format("{:<20} {:>8} obs.", group.group, group.observations);
    for (std::size_t c = 0; c < group.smallest.size(); ++c)
      if (!std::isnan(group.smallest[c]) || !kind.block_component_name)  // carried, held fixed
        line += fmt::format("  {} {}", kind.component_name(r.block, static_cast<int>(c)),
                            sigma_range(kind.unit_of(r.block, static_cast<int>(c)),
                                        group.smallest[c], group.largest[c]));
    write_line(out, line);
    out << fmt::format("{:<20} variance factor {:.4f}; source: {}\n", "", group.variance_factor,
                       group.source);
  }
  out << "Sigmas before the group's variance factor; in the adjustment each is multiplied by\n"
         "the square root of the factor.\n";
}

}  // namespace alidade::io::report
