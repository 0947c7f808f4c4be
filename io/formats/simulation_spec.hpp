// The spec file of `alidade simulate`: `key = value` lines (blanks around
// `=` optional, `#` starts a comment, blank lines ignored) mapping onto
// models::SimulationSpec plus what the written project estimates. Units are
// in the key names; every key and its default is listed at the end of
// docs/simulation.md. Repeated `flight` lines add flights (the first
// replaces the default flight); repeated `estimate` lines add names; any
// other key given twice is an error. Every error is a models::InputError
// naming file:line and the offending token.
#pragma once

#include "alidade/models/block.hpp"
#include "alidade/models/simulation/simulator.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace alidade::io {

struct SimulationRequest {
  models::SimulationSpec spec;
  // Applied to the simulated block before it is written.
  std::vector<models::EstimateRequest> estimates;
  models::GpsDrift gps_drift;  // shift / velocity estimated (scope from the spec)
  models::ImuDrift imu_drift;  // offset / rate and angles estimated
  models::AdjustSettings adjust;
  // The block's nominal camera (given_c_mm, given_x0_mm, given_y0_mm); unset: the truth.
  std::optional<double> given_c_m, given_x0_m, given_y0_m;
  // trajectory_rate_hz, trajectory_wander_deg: write the flight as an SBET
  // trajectory at this rate with this wander angle plus an events file, and
  // a project that reads its GPS and IMU from them (docs/simulation.md).
  std::optional<double> trajectory_rate_hz;
  double trajectory_wander_rad = 0;
};

SimulationRequest read_simulation_spec(const std::filesystem::path& path);
SimulationRequest parse_simulation_spec(std::string_view text, const std::string& name);

// The request's estimates, drifts and adjust settings written into `block`.
void apply_request(const SimulationRequest& request, models::Block& block);

}  // namespace alidade::io
