// A whitespace-separated text trajectory (docs/trajectories.md). `#` starts
// a comment; the first record is the header naming the columns with their
// units in brackets, then one epoch per line in that column order:
//
//   columns time[s] lat[deg] lon[deg] h[m] roll[deg] pitch[deg] heading[deg] vn[m/s] ve[m/s]
//   vd[m/s] 381200.000  41.512345678  2.012345678  1650.213  0.512  -1.204  89.731  0.12  59.98
//   -0.03
//
// Columns (each at most once, any order):
//   required: time [s] (GPS seconds of the week), lat and lon [deg|rad]
//             (WGS84 geodetic), h [m] (ellipsoidal), roll pitch heading
//             [deg|rad] (IMU body relative to local-level N E D, true heading);
//   optional: vn ve vd [m/s] (velocity N E D, all three or none),
//             sigma_n sigma_e sigma_d [m|cm|mm] (position sigmas N E D, all three or none),
//             sigma_roll sigma_pitch sigma_heading [deg|rad|arcsec] (all three or none).
// Times strictly increase. Errors are models::InputError naming FILE:LINE
// and the token: unknown columns or units, missing required columns, a line
// with the wrong number of values, values that are not finite numbers,
// times out of order, fewer than two epochs.
#pragma once

#include "alidade/models/trajectory/trajectory.hpp"

#include <filesystem>
#include <string>
#include <string_view>

namespace alidade::io {

models::EpochTrajectory parse_text_trajectory(std::string_view text, const std::string& name);
models::EpochTrajectory read_text_trajectory(const std::filesystem::path& path,
                                             const std::string& name);

}  // namespace alidade::io
