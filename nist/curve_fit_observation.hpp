// One observation of a curve fit y = f(x; b) as an lsq observation model.
//
//   residual = f(x; b) - y          (computed minus observed, in units of y)
//
// One parameter block: b, of size p = function.parameter_count().
// Data per observation: {x_1, ..., x_k, y}, k = function.predictor_count().
// Jacobian: the 1 x p row df/db from the function's analytic gradient.
// evaluate() returns false where f or its gradient is not finite.
#pragma once

#include "alidade/lsq/observation_model.hpp"
#include "alidade/nist/regression_function.hpp"

#include <memory>
#include <string>

namespace alidade::nist {

class CurveFitObservation final : public lsq::DynamicObservationModel {
 public:
  explicit CurveFitObservation(std::shared_ptr<const RegressionFunction> function);

  std::string kind() const override { return std::string("curve-fit ").append(function_->name()); }
  bool evaluate(const double* data, const double* const* blocks, double* residual,
                double* const* jacobians) const override;

 private:
  std::shared_ptr<const RegressionFunction> function_;
};

}  // namespace alidade::nist
