// Carrying a calibration over from a stored result (see calibration_carry_over.hpp).
#include "alidade/io/project/calibration_carry_over.hpp"

#include "alidade/io/report/stored_result.hpp"

#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

namespace alidade::io {
namespace {

using models::Block;

// One parameter of the block that a calibration can carry: its result.json
// name and where its value lives.
struct Slot {
  std::string name;
  double* value;
};

const char* const kBrown[] = {"k1", "k2", "k3", "p1", "p2"};

void camera_slots(Block& block, std::vector<Slot>& slots) {
  for (models::Camera& camera : block.cameras) {
    const std::string stem = "camera." + camera.id + ".";
    slots.push_back({stem + "c", &camera.c});
    slots.push_back({stem + "x0", &camera.x0});
    slots.push_back({stem + "y0", &camera.y0});
    if (camera.calibration == models::CalibrationModel::ebner) {
      for (int i = 0; i < 12; ++i)
        slots.push_back({stem + "b" + std::to_string(i + 1), &camera.ebner[i]});
      continue;
    }
    double* const brown[] = {&camera.k1, &camera.k2, &camera.k3, &camera.p1, &camera.p2};
    for (int i = 0; i < 5; ++i) slots.push_back({stem + kBrown[i], brown[i]});
  }
}

void mount_slots(Block& block, std::vector<Slot>& slots) {
  for (models::Mount& mount : block.mounts) {
    const std::string stem = "mount." + mount.id + ".";
    for (int c = 0; c < 3; ++c) {
      slots.push_back({stem + "lever." + "xyz"[c], &mount.lever_m_camera(c)});
    }
    const char* const angles[] = {"omega", "phi", "kappa"};
    for (int c = 0; c < 3; ++c)
      slots.push_back({stem + "boresight." + angles[c], &mount.boresight_rad(c)});
  }
}

void sync_slots(Block& block, std::vector<Slot>& slots) {
  for (models::Mount& mount : block.mounts)
    slots.push_back({"mount." + mount.id + ".sync", &mount.sync_s});
}

// Whether a result.json parameter name belongs to a group taken.
bool in_groups(const std::string& name, const CalibrationRequest& request) {
  if (name.rfind("camera.", 0) == 0) return request.camera;
  if (name.rfind("mount.", 0) != 0) return false;
  if (name.ends_with(".sync")) return request.sync;
  return request.mount && (name.find(".lever.") != std::string::npos ||
                           name.find(".boresight.") != std::string::npos);
}

[[noreturn]] void mismatch(const CalibrationRequest& request, const std::string& message) {
  throw models::InputError(request.where, message);
}

// Every slot's parameter in the result, and every parameter of the groups in the slots.
void check_names_match(const CalibrationRequest& request, const std::string& project,
                       const StoredResult& stored, const std::vector<Slot>& slots) {
  for (const Slot& slot : slots)
    if (!stored.value(slot.name))
      mismatch(request, "calibration: " + project + " has " + slot.name + ", which " +
                            request.file + " does not hold (a result of another camera or mount?)");
  for (const std::string& name : stored.names) {
    if (!in_groups(name, request)) continue;
    bool found = false;
    for (const Slot& slot : slots) found = found || slot.name == name;
    if (!found)
      mismatch(request, "calibration: " + request.file + " holds " + name + ", which " + project +
                            " does not have (declare it, or take fewer groups with use=)");
  }
}

// sigma0^2 Q of the slots' parameters; zero where the calibration held one fixed.
Eigen::MatrixXd stored_covariance(const CalibrationRequest& request, const StoredResult& stored,
                                  const std::vector<Slot>& slots) {
  const auto n = static_cast<Eigen::Index>(slots.size());
  Eigen::MatrixXd covariance = Eigen::MatrixXd::Zero(n, n);
  std::vector<std::optional<Eigen::Index>> at;
  for (const Slot& slot : slots) at.push_back(stored.auxiliary_index(slot.name));
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      if (!at[i] || !at[j]) continue;
      const double q = stored.auxiliary_cofactors(*at[i], *at[j]);
      if (!std::isfinite(q))
        mismatch(request, "calibration: " + request.file + " has no cofactor of " + slots[i].name +
                              " and " + slots[j].name);
      covariance(i, j) = stored.sigma0 * stored.sigma0 * q;
    }
  return covariance;
}

}  // namespace

void set_calibration_groups(const std::string& use, CalibrationRequest& request) {
  request.camera = request.mount = request.sync = false;
  std::stringstream list(use);
  std::string group;
  while (std::getline(list, group, ',')) {
    if (group == "camera")
      request.camera = true;
    else if (group == "mount")
      request.mount = true;
    else if (group == "sync")
      request.sync = true;
    else
      throw models::InputError(
          request.where, "calibration: use= takes camera, mount and sync, not '" + group + "'");
  }
  if (!request.camera && !request.mount && !request.sync)
    throw models::InputError(request.where, "calibration: use= names no group");
}

void carry_calibration(const CalibrationRequest& request, const std::string& project,
                       Block& block) {
  const StoredResult stored = read_stored_result(request.file);
  std::vector<Slot> slots;
  if (request.camera) camera_slots(block, slots);
  if (request.mount) mount_slots(block, slots);
  if (request.sync) sync_slots(block, slots);
  check_names_match(request, project, stored, slots);
  models::CalibrationCarryOver carried{request.file, {}, request.weighted, {}, {}, request.where};
  carried.values.resize(static_cast<Eigen::Index>(slots.size()));
  for (size_t i = 0; i < slots.size(); ++i) {
    *slots[i].value = *stored.value(slots[i].name);
    carried.names.push_back(slots[i].name);
    carried.values(static_cast<Eigen::Index>(i)) = *slots[i].value;
  }
  if (request.weighted) carried.covariance = stored_covariance(request, stored, slots);
  block.calibration = std::move(carried);
}

}  // namespace alidade::io
