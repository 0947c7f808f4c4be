// Statistics of one component; see component_statistics.hpp.
#include "alidade/models/pipeline/component_statistics.hpp"

#include <algorithm>
#include <cmath>

namespace alidade::models {

void ComponentAccumulator::add(double x) {
  if (!std::isfinite(x)) {
    ++skipped_;
    return;
  }
  ++count_;
  sum_ += x;
  sum_squares_ += x * x;
  largest_abs_ = std::max(largest_abs_, std::fabs(x));
}

ComponentStatistics ComponentAccumulator::statistics() const {
  ComponentStatistics out;
  out.count = count_;
  out.skipped = skipped_;
  if (count_ == 0) return out;
  const auto n = static_cast<double>(count_);
  out.rms = std::sqrt(sum_squares_ / n);
  out.mean = sum_ / n;
  out.largest_abs = largest_abs_;
  return out;
}

}  // namespace alidade::models
