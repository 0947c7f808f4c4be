// Flight data files of a project, applied once every project file is read
// (docs/trajectories.md):
//
//  - apply_exposure_events (before the references are resolved, so that the
//    strips' t0 see the times): each `events` file sets the exposure time t
//    of the photos it lists (replacing a t= of the photo record); a photo
//    not declared in the project, or timed by two events files, is an error
//    at the events file's line.
//  - attach_trajectories (after): each `trajectory` record gives every photo
//    of its mount a GPS observation (the trajectory's position, the point the
//    mount's lever arm points to, in frame coordinates), an IMU observation
//    (roll, pitch, true heading of the IMU body relative to local-level
//    N E D) and, unless the photo gives v=, the antenna velocity in frame
//    axes, all interpolated at the trajectory time t + time_offset
//    (models/trajectory/). A photo that has a gps or imu record keeps it;
//    the block's notes say how many did. Sigmas: the record's sigma.gps and
//    sigma.imu, else the trajectory's per-epoch sigmas (position N E D
//    carried into frame axes as a covariance), else the `sigma` defaults.
//    A photo outside the trajectory's time span, or between two epochs more
//    than max_gap apart, is an error naming the photo, its time and the span.
// Errors are models::InputError at the record's file:line, with the data
// file's own position (record or line) in the message.
#pragma once

#include "alidade/io/project/parse_state.hpp"

namespace alidade::io {

void apply_exposure_events(ParseState& state);
void attach_trajectories(ParseState& state);

}  // namespace alidade::io
