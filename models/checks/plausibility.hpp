// Plausibility checks of a parsed block, run before the adjustment. Each
// family of checks is one file of models/checks/; every check that finds a
// value no real project can have throws models::InputError naming the
// record's file:line, the value and the likely cause (a unit, a frame, a
// swapped field), so that the user reads the cause instead of its symptom
// (a point "behind the photo", a diverging adjustment). What is merely
// suspect is returned as a warning. docs/troubleshooting.md lists them all.
#pragma once

#include "alidade/models/block.hpp"
#include "alidade/models/checks/warning.hpp"

namespace alidade::models {

// camera_constants_check.cpp: the principal distance within 1 mm .. 2 m and
// the principal point within half of it of the centre.
void check_camera_constants(const Block& block);

// image_format_check.cpp: no image coordinate farther from the principal
// point than 2.5 times the principal distance (beyond the format of any
// frame camera: a super-wide-angle corner is at 1.85 c).
void check_image_coordinates(const Block& block);

// frame_coordinates_check.cpp: given point coordinates, approximations and
// GPS antenna positions within the range of the project's frame.
void check_frame_coordinates(const Block& block);

// imu_track_check.cpp: IMU headings against the azimuth of the GPS track.
void check_imu_heading_units(const Block& block);

// suspect_records_check.cpp: what parses and can be adjusted but is
// suspect (returned, not thrown).
Warnings find_suspect_records(const Block& block);

// All of the above, in the order listed; the warnings of the last.
Warnings check_plausibility(const Block& block);

}  // namespace alidade::models
