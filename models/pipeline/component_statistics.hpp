// Statistics of one component of a set of differences or residuals, with
// what is not a number skipped: a value that is not finite (NaN for a
// coordinate not given or a point not intersected) is not counted, so two
// components of the same points can have different counts.
//
//   count        the finite values x_i
//   skipped      the values left out (not finite)
//   rms          sqrt(sum x_i^2 / count)
//   mean         sum x_i / count (signed: the sign convention of the x_i)
//   largest_abs  max |x_i|
//
// rms, mean and largest_abs are NaN when count is 0. Units are those of the
// x_i (SI).
#pragma once

#include <cstdint>
#include <limits>

namespace alidade::models {

struct ComponentStatistics {
  std::int64_t count = 0;
  std::int64_t skipped = 0;
  double rms = std::numeric_limits<double>::quiet_NaN();
  double mean = std::numeric_limits<double>::quiet_NaN();
  double largest_abs = std::numeric_limits<double>::quiet_NaN();
};

// The x_i added one at a time, in order.
class ComponentAccumulator {
 public:
  void add(double x);
  ComponentStatistics statistics() const;

 private:
  std::int64_t count_ = 0, skipped_ = 0;
  double sum_ = 0, sum_squares_ = 0, largest_abs_ = 0;
};

}  // namespace alidade::models
