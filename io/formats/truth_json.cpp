// truth.json (see truth_json.hpp).
#include "alidade/io/formats/truth_json.hpp"

#include <array>
#include <string>

namespace alidade::io {
namespace {

constexpr std::array<const char*, 3> kXyz{"x", "y", "z"};
constexpr std::array<const char*, 3> kAngles{"omega", "phi", "kappa"};
constexpr std::array<const char*, 3> kRph{"roll", "pitch", "heading"};

void put3(nlohmann::json& out, const std::string& prefix, const std::array<const char*, 3>& names,
          const Eigen::Vector3d& value) {
  for (int i = 0; i < 3; ++i) out[prefix + "." + names[i]] = value[i];
}

void put_camera(nlohmann::json& out, const models::Camera& camera) {
  const std::string prefix = "camera." + camera.id + ".";
  out[prefix + "c"] = camera.c;
  out[prefix + "x0"] = camera.x0;
  out[prefix + "y0"] = camera.y0;
  if (camera.calibration == models::CalibrationModel::ebner) {
    for (size_t i = 0; i < camera.ebner.size(); ++i)
      out[prefix + "b" + std::to_string(i + 1)] = camera.ebner[i];
    return;
  }
  out[prefix + "k1"] = camera.k1;
  out[prefix + "k2"] = camera.k2;
  out[prefix + "k3"] = camera.k3;
  out[prefix + "p1"] = camera.p1;
  out[prefix + "p2"] = camera.p2;
}

// Scope names in problem_builder's order: "block", or the strip IDs.
std::vector<std::string> scopes(const models::Block& block, models::DriftScope scope) {
  if (scope == models::DriftScope::none) return {};
  if (scope == models::DriftScope::block) return {"block"};
  std::vector<std::string> names;
  for (const auto& strip : block.strips) names.push_back(strip.id);
  return names;
}

}  // namespace

nlohmann::json truth_json(const models::SimulatedBlock& simulated, std::uint32_t seed) {
  const models::Block& block = simulated.block;
  const models::SimulationTruth& truth = simulated.truth;
  nlohmann::json parameters = nlohmann::json::object();
  static constexpr std::array<const char*, 6> kEo{"X", "Y", "Z", "omega", "phi", "kappa"};
  for (size_t p = 0; p < block.photos.size(); ++p)
    for (size_t i = 0; i < kEo.size(); ++i)
      parameters["photo." + block.photos[p].id + "." + kEo[i]] = truth.photo_eo[p][i];
  for (size_t p = 0; p < block.points.size(); ++p)
    put3(parameters, "point." + block.points[p].id, {"X", "Y", "Z"}, truth.point_m[p]);
  models::Camera camera = truth.camera;
  camera.id = block.cameras.front().id;
  put_camera(parameters, camera);
  const std::string mount = "mount." + block.mounts.front().id;
  put3(parameters, mount + ".lever", kXyz, truth.lever_m_camera);
  put3(parameters, mount + ".boresight", kAngles, truth.boresight_rad);
  parameters[mount + ".sync"] = truth.sync_s;
  const auto gps_scopes = scopes(block, block.gps_drift.scope);
  for (size_t s = 0; s < gps_scopes.size() && s < truth.gps_shift_m.size(); ++s) {
    put3(parameters, "gps_drift." + gps_scopes[s] + ".shift", kXyz, truth.gps_shift_m[s]);
    put3(parameters, "gps_drift." + gps_scopes[s] + ".velocity", kXyz, truth.gps_velocity_m_s[s]);
  }
  const auto imu_scopes = scopes(block, block.imu_drift.scope);
  for (size_t s = 0; s < imu_scopes.size() && s < truth.imu_offset_rad.size(); ++s) {
    put3(parameters, "imu_drift." + imu_scopes[s] + ".offset", kRph, truth.imu_offset_rad[s]);
    put3(parameters, "imu_drift." + imu_scopes[s] + ".rate", kRph, truth.imu_rate_rad_s[s]);
  }
  static constexpr std::array<const char*, 7> kDatum{
      "shift.x", "shift.y", "shift.z", "scale", "rotation.x", "rotation.y", "rotation.z"};
  for (size_t i = 0; i < kDatum.size(); ++i)
    parameters[std::string("datum.") + kDatum[i]] = truth.datum[i];
  nlohmann::json strips = nlohmann::json::array();
  for (size_t s = 0; s < block.strips.size(); ++s)
    strips.push_back({{"id", block.strips[s].id},
                      {"velocity_m_s", truth.strip_velocity_m_s[s]},
                      {"exposure_interval_s", truth.exposure_interval_s[s]}});
  return {{"format", "alidade-truth/1"},
          {"seed", seed},
          {"parameters", std::move(parameters)},
          {"strips", std::move(strips)}};
}

}  // namespace alidade::io
