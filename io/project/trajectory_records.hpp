// The `trajectory` and `events` records as read (docs/project-format.md,
// docs/trajectories.md): which file, how to read it and what it applies to.
// The files themselves are read once every project file has been parsed
// (trajectory_attachment.hpp). Internal to io.
#pragma once

#include "alidade/io/project/source_position.hpp"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <string_view>

namespace alidade::io {

enum class TrajectoryFormat { sbet, text };

// The default of max_gap=: the longest interval between two epochs that an
// exposure may fall in (a 200 Hz trajectory has 0.005 s).
inline constexpr double kDefaultMaxGapS = 0.1;

struct TrajectoryRecord {
  std::string path;  // the including file's directory joined with FILE; names it in messages
  TrajectoryFormat format = TrajectoryFormat::sbet;
  std::string_view mount;                        // empty: the project's only mount
  std::optional<Eigen::Vector3d> sigma_gps_m;    // frame axes
  std::optional<Eigen::Vector3d> sigma_imu_rad;  // roll, pitch, heading
  double time_offset_s = 0;                      // trajectory time = exposure time t + offset
  double max_gap_s = kDefaultMaxGapS;
  SourcePosition where;
};

struct EventsRecord {
  std::string path;
  SourcePosition where;
};

}  // namespace alidade::io
