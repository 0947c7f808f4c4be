// GPS antenna position at an exposure (ICC paper, equations of sections 2.2 and 2.3, plus
// synchronisation):
//
//   f = X_DT + (1 + mu_DT) R_DT (X0 + L a) + S + V (t - t0) + v dt
//   residual = f[observed] - observed position[observed]          (m)
//
//   geocentric: L = T(lambda, phi) R(omega, phi, kappa), T the local-level ENU ->
//               ECEF rotation at the geodetic position of X0 (Jacobian wrt X0
//               includes dT/dX0);
//   utm:        L = R(mu^j) R(omega, phi, kappa), R(mu^j) = diag(mu, mu, 1),
//               mu = k R/(R + h) (frames.hpp) evaluated at the antenna
//               position of the data, a per-observation constant (its change
//               over the metres between antenna and projection centre is < 1e-8);
//   local:      L = R(omega, phi, kappa).
// R_DT = R(rx, ry, rz) = Rx Ry Rz (full rotation, identity at zero). The
// synchronisation term: the position observed at the recorded exposure time is
// the antenna position at the true exposure plus v dt, v the antenna velocity
// in frame axes and dt the mount's synchronisation offset (s).
//
// The mask selects the observed components (all three, planimetric, height
// only, ...); the residual holds them in the order X, Y, Z (frame axes), each
// with the same formula, Jacobian rows and per-observation constants as in
// the full observation.
//
// Blocks: 0 photo EO (X0, Y0, Z0 m frame axes, omega, phi, kappa rad);
//         1 lever arm a (m, camera axes); 2 GPS drift shift S (m, frame axes);
//         3 GPS drift velocity V (m/s, frame axes); 4 datum transfer
//         (X_DT, Y_DT, Z_DT m, mu_DT, rx, ry, rz rad); 5 sync dt (s).
// Parameters not estimated are fixed blocks held at zero by the engine.
// Data (7, GpsObservationData): antenna position (3, m, frame coordinates:
//           the observed components, and for unobserved ones an
//           approximation, read only by the utm scale mu), t - t0 (s),
//           antenna velocity v (3, m/s, frame axes; unobserved components
//           not read).
//
// The residual size M (1, 2 or 3 observed components) is a compile-time
// constant, so every mask takes the engine's fixed-size normal-term path;
// M = 3 with all components observed evaluates directly into the engine's
// buffers.
#pragma once

#include "alidade/lsq/observation_model.hpp"
#include "alidade/models/block.hpp"

#include <Eigen/Core>

#include <array>
#include <memory>
#include <span>
#include <vector>

namespace alidade::models {

// The data of one GPS observation: the offsets the model reads it at and its
// size, the values by name, and the array the problem builder passes.
struct GpsObservationData {
  static constexpr int kAntennaOffset = 0;                    // antenna position (3)
  static constexpr int kElapsedOffset = kAntennaOffset + 3;   // t - t0 (1)
  static constexpr int kVelocityOffset = kElapsedOffset + 1;  // antenna velocity (3)
  static constexpr int kSize = kVelocityOffset + 3;

  Eigen::Vector3d antenna_m;     // frame coordinates; approximate where not observed
  double elapsed_s = 0;          // t - t0, the exposure since the drift's reference time
  Eigen::Vector3d velocity_m_s;  // antenna velocity, frame axes

  std::array<double, kSize> to_array() const {
    std::array<double, kSize> data;
    for (int c = 0; c < 3; ++c) {
      data[kAntennaOffset + c] = antenna_m[c];
      data[kVelocityOffset + c] = velocity_m_s[c];
    }
    data[kElapsedOffset] = elapsed_s;
    return data;
  }
};

// M observed components, selected by `observed` (M of them true).
template <int M>
class GpsObservationModelOf final : public lsq::SizedObservationModel<M, 7, 6, 3, 3, 3, 7, 1> {
 public:
  explicit GpsObservationModelOf(const Frame& frame,
                                 std::array<bool, 3> observed = {true, true, true});

  std::string kind() const override { return "gps"; }
  bool evaluate(const double* data, const double* const* blocks, double* residual,
                double* const* jacobians) const override;

 private:
  Frame frame_;
  std::array<bool, 3> observed_;
};

extern template class GpsObservationModelOf<1>;
extern template class GpsObservationModelOf<2>;
extern template class GpsObservationModelOf<3>;

// All three components observed.
using GpsObservationModel = GpsObservationModelOf<3>;

static_assert(GpsObservationData::kSize == GpsObservationModelOf<1>::kDataSize);
static_assert(GpsObservationData::kSize == GpsObservationModelOf<2>::kDataSize);
static_assert(GpsObservationData::kSize == GpsObservationModelOf<3>::kDataSize);

// The model of the observed components `observed` (at least one).
std::shared_ptr<lsq::ObservationModel> make_gps_observation_model(const Frame& frame,
                                                                  std::array<bool, 3> observed);

// The antenna velocity v of a photo (frame axes, m/s) in the data of its GPS
// observation:
//   - the photo's `v=` (Photo::velocity_m_s) when given;
//   - otherwise, per component, the central difference
//         v = (X_GPS(after) - X_GPS(before)) / (t(after) - t(before))
//     of the GPS antenna positions of the exposures just before and after it
//     in its strip (in time order; at a strip end the photo itself takes
//     the missing neighbour's place), where both observe that component;
//   - zero for the other components, and for a photo in no strip, without
//     a GPS observation, alone in its strip or between exposures at the
//     same time.
// The problem builder and the GPS/IMU orientation take the same velocity.

// Per photo: the index of its GPS observation in Block::gps (the last one
// when there are several), -1 when it has none.
std::vector<int> gps_observation_of_photo(const Block& block);

// Per strip of Block::strips: its photos in exposure-time order.
std::vector<std::vector<int>> photos_of_strip_in_time_order(const Block& block);

// The velocity of `photo`, with `gps_of_photo` and `photos_of_strip` as the
// two functions above give them.
Eigen::Vector3d antenna_velocity_m_s(const Block& block, int photo,
                                     std::span<const int> gps_of_photo,
                                     const std::vector<std::vector<int>>& photos_of_strip);

}  // namespace alidade::models
