// System-test support: adjust a simulated block and compare the estimates
// with the truth in units of their predicted standard deviation
// sigma = sigma0 sqrt(Q_ii) (a posteriori).
#pragma once

#include "alidade/lsq/adjustment.hpp"
#include "alidade/models/geometry/rotation.hpp"
#include "alidade/models/problem_builder.hpp"
#include "alidade/models/simulation/simulator.hpp"

#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

namespace alidade::testing {

constexpr double kSmallBlockArcmin = std::numbers::pi / 180 / 60;

// A small block: 2 strips of 6 photos at 1:5000, corner control, GPS and IMU,
// a boresight of a few arc-minutes, a lever arm off its nominal value and a
// heading drift for the block.
inline models::SimulationSpec small_spec(std::uint32_t seed) {
  models::SimulationSpec spec;
  spec.seed = seed;
  spec.flights.front().strips = 2;
  spec.flights.front().photos_per_strip = 6;
  spec.boresight_rad = {3 * kSmallBlockArcmin, -1 * kSmallBlockArcmin, 2 * kSmallBlockArcmin};
  spec.lever_given_m_camera = {0.0, 0.0, 1.2};
  spec.lever_m_camera = {0.05, -0.03, 1.25};
  spec.imu_drift_scope = models::DriftScope::block;
  spec.imu_rate_rad_s = {{0, 0, 5e-6}};
  return spec;
}

inline void free_auxiliaries(models::Block& block) {
  block.estimates.push_back({"mount.m1.boresight", std::nullopt, {}});
  block.estimates.push_back({"mount.m1.lever", std::nullopt, {}});
  block.imu_drift.rate = true;
  block.imu_drift.angles = {false, false, true};
}

struct AdjustedBlock {
  std::unique_ptr<models::BlockProblem> built;  // stable address: the covariance points to it
  lsq::SolverSummary summary;
  std::optional<lsq::Covariance> covariance;  // empty when the adjustment did not converge
  std::string covariance_error;               // why the cofactors could not be formed

  double sigma(lsq::BlockId b, int c) const {
    return summary.sigma0 * std::sqrt(covariance->cofactor(b, b)(c, c));
  }
  // rho = Q_ab / sqrt(Q_aa Q_bb) from the cofactor blocks of the two parameters.
  double correlation(lsq::BlockId a, int ca, lsq::BlockId b, int cb) const {
    const double q_ab = covariance->cofactor(a, b)(ca, cb);
    return q_ab /
           std::sqrt(covariance->cofactor(a, a)(ca, ca) * covariance->cofactor(b, b)(cb, cb));
  }
};

inline lsq::SolverOptions test_solver_options() {
  lsq::SolverOptions options;
  options.threads = 2;
  return options;
}

inline AdjustedBlock adjust(const models::Block& block,
                            const lsq::SolverOptions& options = test_solver_options()) {
  AdjustedBlock out;
  out.built = std::make_unique<models::BlockProblem>(models::build_problem(block));
  lsq::Adjustment adjustment(out.built->problem, options);
  out.summary = adjustment.solve();
  if (!out.summary.converged()) return out;
  try {
    out.covariance.emplace(adjustment.covariance());
  } catch (const std::exception& e) {
    out.covariance_error = e.what();
  }
  return out;
}

// One free auxiliary parameter component against its truth.
struct AuxiliaryError {
  std::string name;
  double estimate = 0, truth = 0, sigma = 0;
  double normalised() const { return (estimate - truth) / sigma; }
};

// The truth of every component of the auxiliary blocks, in problem_builder's layout.
inline std::vector<std::pair<lsq::BlockId, std::vector<double>>> auxiliary_truth(
    const models::BlockProblem& built, const models::SimulationTruth& truth) {
  auto v3 = [](const Eigen::Vector3d& v) { return std::vector<double>{v.x(), v.y(), v.z()}; };
  const models::Camera& c = truth.camera;
  std::vector<double> camera{c.c, c.x0, c.y0};
  if (c.calibration == models::CalibrationModel::brown)
    camera.insert(camera.end(), {c.k1, c.k2, c.k3, c.p1, c.p2});
  else
    camera.insert(camera.end(), c.ebner.begin(), c.ebner.end());
  std::vector<std::pair<lsq::BlockId, std::vector<double>>> out{
      {built.camera[0], camera},
      {built.lever[0], v3(truth.lever_m_camera)},
      {built.boresight[0], v3(truth.boresight_rad)},
      {built.sync[0], {truth.sync_s}},
      {built.datum, std::vector<double>(truth.datum.begin(), truth.datum.end())}};
  for (size_t s = 0; s < built.gps_shift.size(); ++s) {
    out.push_back({built.gps_shift[s], v3(truth.gps_shift_m[s])});
    out.push_back({built.gps_velocity[s], v3(truth.gps_velocity_m_s[s])});
  }
  for (size_t s = 0; s < built.imu_offset.size(); ++s) {
    out.push_back({built.imu_offset[s], v3(truth.imu_offset_rad[s])});
    out.push_back({built.imu_rate[s], v3(truth.imu_rate_rad_s[s])});
  }
  return out;
}

// Errors of the free (or weighted) auxiliary components; angles differenced
// on the circle.
inline std::vector<AuxiliaryError> auxiliary_errors(const AdjustedBlock& adjusted,
                                                    const models::SimulationTruth& truth) {
  const lsq::Problem& problem = adjusted.built->problem;
  std::vector<AuxiliaryError> out;
  for (const auto& [block, values] : auxiliary_truth(*adjusted.built, truth))
    for (int c = 0; c < problem.block_size(block); ++c) {
      if (problem.state(block, c) == lsq::ComponentState::fixed) continue;
      AuxiliaryError e;
      e.name = problem.component_name(block, c);
      e.truth = values[c];
      e.estimate = values[c] + models::wrap_angle(problem.values(block)[c] - values[c]);
      e.sigma = adjusted.sigma(block, c);
      out.push_back(e);
    }
  return out;
}

inline double rms_normalised(const std::vector<AuxiliaryError>& errors) {
  double sum = 0;
  for (const auto& e : errors) sum += e.normalised() * e.normalised();
  return std::sqrt(sum / static_cast<double>(errors.size()));
}

}  // namespace alidade::testing
