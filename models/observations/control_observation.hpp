// Ground control: the given coordinates of a point, all three (3D),
// planimetric (first two) or height only (third), selected by a mask.
//
//   residual = P[observed] - given[observed]           (m, frame axes)
//
// computed (the point's current coordinates) minus observed, in the frame's
// axes (ECEF X Y Z, UTM E N h or local E N U).
// Block: 0 point (X, Y, Z m). Data (3, ControlObservationData): given X, Y,
// Z (m; unobserved components are not read). The residual holds the
// observed components in the order X, Y, Z.
#pragma once

#include "alidade/lsq/observation_model.hpp"

#include <Eigen/Core>

#include <array>

namespace alidade::models {

// The data of one control observation: the offsets the model reads it at
// and its size, the values by name, and the array the problem builder passes.
struct ControlObservationData {
  static constexpr int kGivenOffset = 0;  // given X, Y, Z (3)
  static constexpr int kSize = kGivenOffset + 3;

  Eigen::Vector3d given_m;  // frame coordinates

  std::array<double, kSize> to_array() const {
    std::array<double, kSize> data;
    for (int c = 0; c < 3; ++c) data[kGivenOffset + c] = given_m[c];
    return data;
  }
};

class ControlObservationModel final : public lsq::DynamicObservationModel {
 public:
  static constexpr int kDataSize = ControlObservationData::kSize;

  explicit ControlObservationModel(std::array<bool, 3> observed);

  std::string kind() const override { return "control"; }
  bool evaluate(const double* data, const double* const* blocks, double* residual,
                double* const* jacobians) const override;

 private:
  std::array<bool, 3> observed_;
};

}  // namespace alidade::models
