// Binary search of the epochs around an exposure (see trajectory_lookup.hpp).
#include "alidade/models/trajectory/trajectory_lookup.hpp"

#include <cstdio>

namespace alidade::models {

TrajectoryLookup state_at_time(const Trajectory& trajectory, double t_s, double max_gap_s) {
  TrajectoryLookup out;
  const std::size_t n = trajectory.size();
  if (n == 0 || t_s < trajectory.time_s(0)) {
    out.status = LookupStatus::before_span;
    return out;
  }
  if (t_s > trajectory.time_s(n - 1)) {
    out.status = LookupStatus::after_span;
    return out;
  }
  // The last epoch with time <= t: lo satisfies it, hi does not (or is n).
  std::size_t lo = 0, hi = n;
  while (hi - lo > 1) {
    const std::size_t mid = lo + (hi - lo) / 2;
    (trajectory.time_s(mid) <= t_s ? lo : hi) = mid;
  }
  // An exposure on an epoch uses the interval ending there when that is no
  // gap, so that the epoch at the end of a span or before a gap counts.
  if (trajectory.time_s(lo) == t_s && lo > 0 &&
      trajectory.time_s(lo) - trajectory.time_s(lo - 1) <= max_gap_s)
    --lo;
  out.before = lo;
  const std::size_t after = lo + 1 < n ? lo + 1 : lo;
  if (trajectory.time_s(after) - trajectory.time_s(lo) > max_gap_s) {
    out.status = LookupStatus::in_gap;
    return out;
  }
  out.state = interpolate_epochs(trajectory.epoch(lo), trajectory.epoch(after), t_s);
  return out;
}

std::string describe_span(const Trajectory& trajectory) {
  if (trajectory.size() == 0) return "no epochs";
  char text[96];
  std::snprintf(text, sizeof text, "%.6f .. %.6f s (%zu epochs)", trajectory.time_s(0),
                trajectory.time_s(trajectory.size() - 1), trajectory.size());
  return text;
}

}  // namespace alidade::models
