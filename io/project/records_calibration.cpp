// The `calibration` record (docs/project-format.md):
//     calibration FILE [use=camera,mount,sync] [weighted]
// FILE is a result.json of an earlier adjustment, relative to the file that
// holds the record. The parameters are carried over once every file has
// been read (io/project/calibration_carry_over.hpp), so the record may come
// before the cameras and mounts it sets.
#include "alidade/io/project/calibration_carry_over.hpp"
#include "alidade/io/project/record_parsers.hpp"

#include <filesystem>

namespace alidade::io {
namespace {

void read_calibration(Record& record, ParseState& state) {
  if (state.calibration)
    record.fail("second 'calibration' record; the first is at " + state.calibration->where.file +
                    ":" + std::to_string(state.calibration->where.line),
                record.name());
  record.expect_fields(1, 2, "FILE [weighted] (quote a path with blanks)");
  const Token* use = record.key("use");
  record.finish();
  const SourcePosition& at = record.position();
  CalibrationRequest request;
  request.where = {*at.file, at.line};
  if (record.field_count() == 2) {
    if (record.field(1) != "weighted") record.fail("expected 'weighted'", record.field(1));
    request.weighted = true;
  }
  if (use != nullptr) set_calibration_groups(std::string(use->value), request);
  const std::filesystem::path holder(*at.file);
  request.file =
      (holder.parent_path() / std::filesystem::path(record.field(0))).lexically_normal().string();
  state.calibration = std::move(request);
}

}  // namespace

std::span<const RecordReader> calibration_records() {
  static const RecordReader kRecords[] = {
      {"calibration", [](Record& r, Units&, ParseState& s) { read_calibration(r, s); }},
  };
  return kRecords;
}

}  // namespace alidade::io
