// Report section: the residuals of the observations of each photo itself
// (the kinds that refer to a photo and not to a point: GPS and IMU), one row
// per photo, strip by strip in time order, v = computed - observed in the
// natural unit of each kind (models/observations/observation_kind.hpp);
// '*' marks an observation rejected by data snooping, '-' a component not observed.
#include "alidade/io/report/display_units.hpp"
#include "alidade/io/report/report_sections.hpp"

#include "alidade/models/observations/observation_kind.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <string_view>
#include <vector>

namespace alidade::io::report {

namespace {

// Per photo (index into the block) its photo observations, by kind.
using PhotoRows =
    std::map<int, std::map<models::ObservationKind, const models::ObservationResult*>>;

PhotoRows photo_rows(const models::AdjustmentResult& r,
                     std::vector<models::ObservationKind>& kinds) {
  PhotoRows rows;
  for (const auto& o : r.observations) {
    const models::ObservationKindInfo& kind = models::describe(o.kind);
    if (kind.point(r.block, o.index) >= 0) continue;
    const int photo = kind.photo(r.block, o.index);
    if (photo < 0) continue;
    rows[photo][o.kind] = &o;
    if (std::find(kinds.begin(), kinds.end(), o.kind) == kinds.end()) kinds.push_back(o.kind);
  }
  return rows;
}

std::string cells(const models::ObservationKindInfo& kind, const models::ObservationResult* o) {
  std::vector<std::string> text(static_cast<std::size_t>(kind.full_size()), "-");
  const int decimals = kind.unit == models::Quantity::length ? 3 : 2;
  if (o != nullptr)
    for (std::size_t c = 0; c < o->residual.size(); ++c)
      text[o->components[c]] =
          fmt::format("{:.{}f}", to_display(kind.unit, o->residual[c]), decimals);
  std::string line;
  for (const auto& t : text) line += fmt::format(" {:>11}", t);
  return line + (o != nullptr && o->rejected ? "*" : " ");
}

std::string header(const std::vector<models::ObservationKind>& kinds) {
  std::string line = fmt::format("{:<20}", "photo");
  for (const auto k : kinds) {
    const models::ObservationKindInfo& kind = models::describe(k);
    for (int c = 0; c < kind.full_size(); ++c)
      line += fmt::format(" {:>11}", fmt::format("{}.{}", kind.name, kind.component_name(c)));
    line += ' ';
  }
  return line;
}

}  // namespace

void write_photo_residuals(const models::AdjustmentResult& r, std::ostream& out) {
  std::vector<models::ObservationKind> kinds;
  const PhotoRows rows = photo_rows(r, kinds);
  if (rows.empty()) return;
  heading(out, "GPS and IMU residuals per photo, strip by strip");
  std::string units = "units:";
  for (const auto k : kinds)
    units += fmt::format(" {} {}", models::describe(k).name,
                         display_unit(models::describe(k).unit).name);
  out << units << "; v = computed - observed, '*' rejected\n";
  std::map<int, std::vector<int>> strips;  // strip (-1: none) -> photos
  for (const auto& [photo, _] : rows) strips[r.block.photos[photo].strip].push_back(photo);
  for (auto& [strip, photos] : strips) {
    std::stable_sort(photos.begin(), photos.end(),
                     [&](int a, int b) { return r.block.photos[a].t_s < r.block.photos[b].t_s; });
    const bool named = strip >= 0 && strip < static_cast<int>(r.block.strips.size());
    out << fmt::format("\nstrip {}\n", named ? r.block.strips[strip].id : "(none)");
    write_line(out, header(kinds));
    for (const int photo : photos) {
      std::string line = fmt::format("{:<20}", r.block.photos[photo].id);
      for (const auto k : kinds) {
        const auto& of_photo = rows.at(photo);
        const auto it = of_photo.find(k);
        line += cells(models::describe(k), it == of_photo.end() ? nullptr : it->second);
      }
      write_line(out, line);
    }
  }
}

}  // namespace alidade::io::report
