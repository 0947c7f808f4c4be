// IMU attitude (roll, pitch, heading) at an exposure (ICC paper, sections 2.2 and 2.3):
//
//   L = P_ned A R(omega, phi, kappa) D R_mis^T
//   Roll    = atan2(L32, L33) + DR0 + DR1 (t - t0)
//   Pitch   = asin(-L31)      + DP0 + DP1 (t - t0)
//   Heading = atan2(L21, L11) + DH0 + DH1 (t - t0)
//   residual = wrap(computed - observed) to (-pi, pi], for the observed angles (rad)
//
// P_ned = [0 1 0; 1 0 0; 0 0 -1] (ENU -> NED), D = diag(1, -1, -1) (body-type
// axes -> camera axes), R_mis = R(boresight omega, phi, kappa) (camera -> IMU),
// and A = enu_from_attitude_axes(frame, p_ref) (frames.hpp) rotates the axes of
// the photo attitude into local-level ENU:
//   geocentric: A = I (the attitude is relative to local level at the centre);
//   utm:        A = T^T(lambda, phi) J_geo^gc J_utm^geo R(mu) (ICC paper, section 2.3);
//   local:      A = T^T(photo) T(origin).
// A is evaluated at the reference position p_ref of the data (the exposure
// position from the GPS/IMU solution, frame coordinates) and is a constant of
// the observation: the convergence changes by about tan(lat)/R = 1.6e-7 rad
// per metre at 45 degrees, negligible for p_ref within metres of the centre.
// The geocentric model does not read p_ref.
//
// Blocks: 0 photo EO (6: X0, Y0, Z0, omega, phi, kappa; the position columns
//         are zero); 1 boresight (omega, phi, kappa rad, camera -> IMU);
//         2 IMU offset (DR0, DP0, DH0 rad); 3 IMU drift rate (DR1, DP1, DH1 rad/s).
// Data (7, ImuObservationData): observed roll, pitch, heading (rad;
//           unobserved ones are not read), t - t0 (s), p_ref (3, m, frame
//           coordinates).
// The mask given to the constructor selects the observed angles; the residual
// holds them in the order roll, pitch, heading.
#pragma once

#include "alidade/lsq/observation_model.hpp"
#include "alidade/models/block.hpp"

#include <Eigen/Core>

#include <array>

namespace alidade::models {

// The data of one IMU observation: the offsets the model reads it at and its
// size, the values by name, and the array the problem builder passes.
struct ImuObservationData {
  static constexpr int kAnglesOffset = 0;                      // roll, pitch, heading (3)
  static constexpr int kElapsedOffset = kAnglesOffset + 3;     // t - t0 (1)
  static constexpr int kReferenceOffset = kElapsedOffset + 1;  // p_ref (3)
  static constexpr int kSize = kReferenceOffset + 3;

  Eigen::Vector3d rph_rad;      // observed roll, pitch, heading
  double elapsed_s = 0;         // t - t0, the exposure since the drift's reference time
  Eigen::Vector3d reference_m;  // p_ref, frame coordinates

  std::array<double, kSize> to_array() const {
    std::array<double, kSize> data;
    for (int c = 0; c < 3; ++c) {
      data[kAnglesOffset + c] = rph_rad[c];
      data[kReferenceOffset + c] = reference_m[c];
    }
    data[kElapsedOffset] = elapsed_s;
    return data;
  }
};

class ImuObservationModel final : public lsq::DynamicObservationModel {
 public:
  static constexpr int kDataSize = ImuObservationData::kSize;

  ImuObservationModel(const Frame& frame, std::array<bool, 3> observed);

  std::string kind() const override { return "imu"; }
  bool evaluate(const double* data, const double* const* blocks, double* residual,
                double* const* jacobians) const override;

 private:
  Frame frame_;
  std::array<bool, 3> observed_;
};

}  // namespace alidade::models
