// Curve-fit observation: residual = f(x; b) - y with the analytic gradient.
#include "alidade/nist/curve_fit_observation.hpp"

#include <cmath>
#include <span>

namespace alidade::nist {

CurveFitObservation::CurveFitObservation(std::shared_ptr<const RegressionFunction> function)
    : lsq::DynamicObservationModel(1, {function->parameter_count()},
                                   function->predictor_count() + 1),
      function_(std::move(function)) {}

bool CurveFitObservation::evaluate(const double* data, const double* const* blocks,
                                   double* residual, double* const* jacobians) const {
  const int k = function_->predictor_count();
  const int p = function_->parameter_count();
  double* gradient = jacobians ? jacobians[0] : nullptr;
  const double f = function_->evaluate(std::span<const double>(data, k),
                                       std::span<const double>(blocks[0], p), gradient);
  residual[0] = f - data[k];
  if (!std::isfinite(residual[0])) return false;
  if (gradient) {
    for (int j = 0; j < p; ++j) {
      if (!std::isfinite(gradient[j])) return false;
    }
  }
  return true;
}

}  // namespace alidade::nist
