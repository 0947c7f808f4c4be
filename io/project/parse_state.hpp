// The state of one project parse, shared by the record parsers and the
// reference resolver: the block being filled (SI units), the file texts and
// names it views into, the identifier indexes, and the references by name
// that are resolved once every file has been read (records may appear in any
// order). Internal to io.
#pragma once

#include "alidade/io/project/calibration_carry_over.hpp"
#include "alidade/io/project/id_index.hpp"
#include "alidade/io/project/source_position.hpp"
#include "alidade/io/project/trajectory_records.hpp"
#include "alidade/models/block.hpp"

#include <cstddef>
#include <deque>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

namespace alidade::io {

struct ParseState {
  models::Block block;

  // File contents and display names; every view below points into them, so
  // they only grow until the parse ends.
  std::deque<std::string> texts;
  std::deque<std::string> file_names;

  // Identifier -> index into the block's vector, filled at each declaration.
  IdIndex cameras, mounts, strips, photos, points;

  // References by identifier, parallel to the block's vectors; an empty view
  // means "not given".
  std::vector<std::string_view> mount_camera;
  std::vector<std::string_view> photo_mount, photo_strip;
  std::vector<std::string_view> gps_photo, imu_photo;

  // Image observations are resolved as they are read; those naming a photo
  // or point not declared yet are resolved at the end.
  struct ForwardImage {
    std::size_t image;
    std::string_view photo, point;
  };
  std::vector<ForwardImage> forward_images;

  // The photo index of `id`, or -1; remembers the last photo found, since
  // image records usually come photo by photo.
  int photo_index(std::string_view id) {
    if (id == last_photo_id) return last_photo;
    const int found = photos.find(id);
    if (found >= 0) {
      last_photo_id = id;
      last_photo = found;
    }
    return found;
  }
  std::string_view last_photo_id;
  int last_photo = -1;

  // Records that may appear once per project, with where they were given.
  std::vector<std::pair<std::string_view, SourcePosition>> singular_records;
  // Parameter names of `estimate` records, with where they were given.
  std::unordered_map<std::string, SourcePosition> estimated;

  // The `calibration` record, carried over when the parse ends.
  std::optional<CalibrationRequest> calibration;
  // `trajectory` and `events` records, read once every file is parsed.
  std::vector<TrajectoryRecord> trajectories;
  std::vector<EventsRecord> events;

  std::size_t record_count = 0;
  // The threads that read long runs of records and resolve forward images.
  int threads = 1;
};

}  // namespace alidade::io
