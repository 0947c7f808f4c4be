// Finding the epochs around an exposure time in a trajectory (binary search
// over its strictly increasing times) and interpolating there
// (trajectory_interpolation.hpp). A time outside [t_first, t_last], or
// between two epochs more than `max_gap_s` apart, has no state: the caller
// names the photo.
#pragma once

#include "alidade/models/trajectory/trajectory.hpp"
#include "alidade/models/trajectory/trajectory_interpolation.hpp"

#include <cstddef>
#include <string>

namespace alidade::models {

enum class LookupStatus { inside, before_span, after_span, in_gap };

struct TrajectoryLookup {
  LookupStatus status = LookupStatus::inside;
  std::size_t before = 0;  // epoch at or before t (inside, in_gap)
  ExposureState state;     // inside only
};

TrajectoryLookup state_at_time(const Trajectory& trajectory, double t_s, double max_gap_s);

// "t_first .. t_last s (N epochs)", for messages.
std::string describe_span(const Trajectory& trajectory);

}  // namespace alidade::models
