// Exposure events: the exposure time of each photo, as a camera's event
// log delivers it. A text file, one record per line, `#` starts a comment,
// blank lines are ignored:
//
//   time_system gps                 # first record: GPS time, seconds of the week
//   1001 381200.5213                # PHOTO_ID TIME, seconds
//   1002 381203.0107
//
// `time_system gps` gives the times as they are (the time system of an SBET
// trajectory); `time_system utc leap_seconds=N` gives UTC seconds of the GPS
// week, converted to GPS time by adding N (18 since 2017). Each photo may
// appear once; times need not be sorted. Errors are models::InputError
// naming FILE:LINE and the offending token: a missing or unknown
// time_system, a line without exactly two fields, a time that is not a
// finite number, a photo listed twice, a missing file.
#pragma once

#include "alidade/models/input_error.hpp"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace alidade::io {

struct ExposureEvent {
  std::string photo;
  double t_gps_s = 0;
  int line = 0;
};

std::vector<ExposureEvent> parse_events(std::string_view text, const std::string& name);
std::vector<ExposureEvent> read_events_file(const std::filesystem::path& path,
                                            const std::string& name);

}  // namespace alidade::io
