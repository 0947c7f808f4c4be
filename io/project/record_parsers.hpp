// The record parsers of the project format (docs/project-format.md), one per
// record, registered by the file that holds them (records_*.cpp). Each reads
// one Record into the ParseState, in SI units, with the default units in
// force at that line; references to other records are kept
// by identifier and resolved after the last file (see reference_resolver.hpp).
// Every key is described in docs/project-format.md. Internal to io.
#pragma once

#include "alidade/io/project/parse_state.hpp"
#include "alidade/io/project/quantity.hpp"
#include "alidade/io/project/record.hpp"

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace alidade::io {

// The reader of one record: reads it into the state with the default units
// in force at its line (`units` changes them). A record that may come by the
// million also names how to make room for `count` more of it before a file
// is read; records that share that function share one count.
//
// An `independent` reader changes no units and looks nothing up in the
// state: it only appends to the block's images and points (declaring the
// points' identifiers) and to the references resolved later. Long runs of
// such records are read on several threads, each chunk into a state of its
// own, and appended in file order (record_runs.hpp).
struct RecordReader {
  std::string_view name;
  void (*read)(Record& record, Units& units, ParseState& state);
  void (*reserve)(ParseState& state, std::size_t count) = nullptr;
  bool independent = false;
};

// Each reader file registers the readers of its records, the most frequent first.
std::span<const RecordReader> observation_records();  // image gps imu
std::span<const RecordReader> point_records();        // point control check (one identifier space)
std::span<const RecordReader> sensor_records();       // photo strip camera mount
std::span<const RecordReader> setting_records();      // units title frame sigma adjust gps_drift
                                                      // imu_drift datum_transfer
std::span<const RecordReader> estimate_records();     // estimate NAME... sigma.NAME=
std::span<const RecordReader> datum_records();        // fix NAME..., datum free [points=]
std::span<const RecordReader> calibration_records();  // calibration FILE
std::span<const RecordReader> trajectory_records();   // trajectory events

// The full a priori covariance of a gps, imu or control record from cov=:
// the 6 upper-triangle entries row by row (xx,xy,xz,yy,yz,zz), plain numbers
// in the square of the record's default unit `unit_si` (SI units per
// written unit). nullopt without cov=. Fails unless the matrix is positive
// definite, when sigma= is given too, or when a component is not observed.
std::optional<Eigen::Matrix3d> covariance_key(Record& record, double unit_si,
                                              const std::array<bool, 3>& observed);

// Adds `id` to `index` as the next element of `items`; fails when the
// identifier is declared already. `what` names the identifier space.
template <class Items>
void declare(IdIndex& index, std::string_view id, const Items& items, std::string_view what,
             const SourcePosition& position) {
  const auto [first_index, inserted] = index.insert(id, static_cast<int>(items.size()));
  if (!inserted) {
    const models::SourceLocation& first = items[static_cast<std::size_t>(first_index)].where;
    fail(position,
         "duplicate " + std::string(what) + " ID, first declared at " + first.file + ":" +
             std::to_string(first.line),
         id);
  }
}

}  // namespace alidade::io
