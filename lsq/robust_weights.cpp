// Robust weight functions; see robust_weights.hpp.
#include "alidade/lsq/robust_weights.hpp"

#include <algorithm>
#include <cmath>

namespace alidade::lsq {

double RobustSettings::constant() const {
  return function == RobustFunction::huber ? huber_k : danish_c;
}

std::string RobustSettings::validate() const {
  if (!(huber_k > 0) || !std::isfinite(huber_k)) return "huber_k must be positive and finite";
  if (!(danish_c > 0) || !std::isfinite(danish_c)) return "danish_c must be positive and finite";
  if (!(floor > 0 && floor <= 1)) return "floor must lie in (0, 1]";
  return {};
}

double huber_weight(double t, double k) {
  t = std::abs(t);
  return t <= k ? 1.0 : k / t;
}

double danish_weight(double t, double c) {
  t = std::abs(t);
  if (t <= c) return 1.0;
  const double u = t / c;
  return std::exp(1.0 - u * u);
}

double robust_weight(double t, const RobustSettings& settings) {
  const double w = settings.function == RobustFunction::huber ? huber_weight(t, settings.huber_k)
                                                              : danish_weight(t, settings.danish_c);
  return std::max(w, settings.floor);
}

double standardised_residual(const Reliability& reliability, ObservationId i, double weight) {
  const auto begin = reliability.first[i];
  const auto end = i + 1 < static_cast<ObservationId>(reliability.first.size())
                       ? reliability.first[i + 1]
                       : static_cast<std::int64_t>(reliability.w.size());
  double largest = 0;
  const double scale = 1.0 / std::sqrt(weight);
  for (auto k = begin; k < end; ++k) {
    const double w = reliability.w[k];
    if (std::isfinite(w)) largest = std::max(largest, std::abs(w) * scale);
  }
  return largest;
}

}  // namespace alidade::lsq
