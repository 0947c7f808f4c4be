// Parsers of the datum records (docs/project-format.md, "Datum"):
//
//   fix NAME...                       photos, points or their components held
//                                     at their given values: photo.ID,
//                                     photo.ID.{X,Y,Z,omega,phi,kappa},
//                                     point.ID, point.ID.{X,Y,Z}
//   datum free [points=all|ID,...]    free network: inner constraints on the
//                                     listed points (all by default)
//
// Names go into Block::fixes as written; the problem builder resolves them
// (unknown photos or points, contradictions with `estimate`). `datum` may
// appear once per project.
#include "alidade/io/project/parameter_components.hpp"
#include "alidade/io/project/record_parsers.hpp"

#include <limits>

namespace alidade::io {

namespace {

bool names_photo_or_point(std::string_view name) {
  return (name.starts_with("photo.") || name.starts_with("point.")) &&
         !parameter_components(name).empty();
}

void read_fix(Record& record, ParseState& state) {
  record.expect_fields(1, std::numeric_limits<std::size_t>::max(), "fix NAME...");
  for (std::size_t i = 0; i < record.field_count(); ++i) {
    const std::string_view name = record.id(i);
    if (!names_photo_or_point(name)) {
      record.fail(
          "expected photo.ID, photo.ID.X|Y|Z|omega|phi|kappa, point.ID or point.ID.X|Y|Z "
          "(other parameters are fixed unless `estimate` names them)",
          name);
    }
    state.block.fixes.push_back({std::string(name), record.position().location()});
  }
  record.finish();
}

// The points= list: `all` or comma-separated point IDs, each at most once.
std::vector<std::string> chosen_points(const Record& record, const Token& token) {
  std::vector<std::string> points;
  if (token.value == "all") return points;
  std::string_view rest = token.value;
  while (true) {
    const std::size_t comma = rest.find(',');
    const std::string id(rest.substr(0, comma));
    if (id.empty()) record.fail("expected points=all or a list of point IDs", token.text);
    for (const std::string& listed : points)
      if (listed == id) record.fail("point '" + id + "' listed twice", token.text);
    points.push_back(id);
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  return points;
}

void read_datum(Record& record, ParseState& state) {
  for (const auto& [name, position] : state.singular_records)
    if (name == record.name())
      record.fail("second 'datum' record; the first is at " + *position.file + ":" +
                      std::to_string(position.line),
                  name);
  state.singular_records.emplace_back(record.name(), record.position());
  record.expect_fields(1, 1, "datum free [points=all|ID,...]");
  if (record.field(0) != "free")
    record.fail("expected 'datum free' (a fixed datum is written with `fix`)", record.field(0));
  models::FreeNetwork& network = state.block.free_network;
  if (const Token* points = record.key("points")) network.points = chosen_points(record, *points);
  record.finish();
  network.free = true;
  network.where = record.position().location();
}

}  // namespace

std::span<const RecordReader> datum_records() {
  static constexpr RecordReader kRecords[] = {
      {"fix", [](Record& r, Units&, ParseState& s) { read_fix(r, s); }},
      {"datum", [](Record& r, Units&, ParseState& s) { read_datum(r, s); }},
  };
  return kRecords;
}

}  // namespace alidade::io
