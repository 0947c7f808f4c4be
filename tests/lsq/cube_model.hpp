// Test support: a one-unknown observation model whose steps are easy to
// reason about. One observation l of a^3: residual a^3 - l, Jacobian 3 a^2.
// Started near a = 0 the Gauss-Newton step -(a^3 - l) / (3 a^2) overshoots by
// orders of magnitude.
#pragma once

#include "lsq/observation_model.hpp"

#include <string>

namespace alidade::testing {

class CubeModel final : public lsq::SizedObservationModel<1, 1, 1> {
 public:
  std::string kind() const override { return "cube"; }
  bool evaluate(const double* data, const double* const* blocks, double* residual,
                double* const* jacobians) const override {
    const double a = blocks[0][0];
    residual[0] = a * a * a - data[0];
    if (jacobians && jacobians[0]) jacobians[0][0] = 3 * a * a;
    return true;
  }
};

}  // namespace alidade::testing
