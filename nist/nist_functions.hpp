// The 27 model functions of the NIST StRD nonlinear regression problems,
// each with a hand-derived analytic gradient, looked up by the NIST name
// ("Misra1a", "MGH09", ...).
//
// The formulas are those printed in the NIST files, with two points fixed by
// the data rather than by the formula alone:
//   - Nelson is fitted in the log of the response, log(y) = b1 - b2*x1*exp(-b3*x2);
//     response() maps the observed y to log(y).
//   - Roszman1 uses the quadrant-aware arctangent,
//     y = b1 - b2*x - atan2(b3, x - b4)/pi, which is the branch the certified
//     b1 of the shared data corresponds to.
// Parameters are b1..bp at indices 0..p-1; predictors x1..xk at 0..k-1.
#pragma once

#include "alidade/nist/regression_function.hpp"

#include <memory>
#include <span>
#include <string_view>

namespace alidade::nist {

class NistFunction final : public RegressionFunction {
 public:
  using Formula = double (*)(const double* x, const double* b, double* gradient);

  NistFunction(std::string_view name, int parameter_count, int predictor_count, bool log_response,
               Formula formula)
      : name_(name),
        parameter_count_(parameter_count),
        predictor_count_(predictor_count),
        log_response_(log_response),
        formula_(formula) {}

  std::string name() const override { return std::string(name_); }
  int parameter_count() const override { return parameter_count_; }
  int predictor_count() const override { return predictor_count_; }
  double evaluate(std::span<const double> x, std::span<const double> b,
                  double* gradient) const override;

  // The quantity the function predicts, from the observed response y:
  // log(y) for Nelson, y for every other problem.
  double response(double y) const;

 private:
  std::string_view name_;
  int parameter_count_;
  int predictor_count_;
  bool log_response_;
  Formula formula_;
};

// The 27 names in NIST's order: lower, average, then higher difficulty.
std::span<const std::string_view> nist_function_names();

// The function of the named problem; null when `name` is not an StRD problem.
std::shared_ptr<const NistFunction> nist_function(std::string_view name);

}  // namespace alidade::nist
