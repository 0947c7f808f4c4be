// A regression function y = f(x; b): a scalar response of k predictors x and
// p parameters b, with its analytic gradient df/db.
//
// Contract: evaluate() returns f(x; b) and, when `gradient` is not null,
// writes df/db_j to gradient[j] for j = 0..p-1. `x` holds
// predictor_count() values and `b` parameter_count() values. The result is
// not finite where f is undefined at (x, b); callers check it.
#pragma once

#include <span>
#include <string>

namespace alidade::nist {

class RegressionFunction {
 public:
  virtual ~RegressionFunction() = default;

  virtual std::string name() const = 0;
  virtual int parameter_count() const = 0;
  virtual int predictor_count() const = 0;

  virtual double evaluate(std::span<const double> x, std::span<const double> b,
                          double* gradient) const = 0;
};

}  // namespace alidade::nist
