// A GNSS/INS trajectory as the adjustment reads it: epochs in strictly
// increasing time, each a geodetic position of the GPS antenna (WGS84
// latitude, longitude in rad, ellipsoidal height in m), optionally its
// velocity in local-level N E D (m/s), and the attitude of the IMU body
// (x forward, y right, z down) relative to local-level N E D at the epoch as
// roll, pitch and true heading (rad, L = Rz(heading) Ry(pitch) Rx(roll),
// docs/project-format.md "IMU: roll, pitch, heading").
//
// A Trajectory is a view: the SBET reader serves its epochs from a
// memory-mapped file, the text reader from a vector; neither holds more than
// the file. `describe(i)` names epoch i in messages ("record 12", "line 40").
#pragma once

#include "alidade/models/geometry/frames.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace alidade::models {

struct TrajectoryEpoch {
  double t_s = 0;
  Geodetic position;
  std::optional<Eigen::Vector3d> v_ned_m_s;
  Eigen::Vector3d rph_rad = Eigen::Vector3d::Zero();  // relative to local-level N E D
  // Optional per-epoch a priori sigmas: position N E D (m), roll pitch heading (rad).
  std::optional<Eigen::Vector3d> sigma_ned_m;
  std::optional<Eigen::Vector3d> sigma_rph_rad;
};

class Trajectory {
 public:
  virtual ~Trajectory() = default;
  virtual std::size_t size() const = 0;
  virtual double time_s(std::size_t i) const = 0;
  virtual TrajectoryEpoch epoch(std::size_t i) const = 0;
  virtual std::string describe(std::size_t i) const = 0;
  virtual const std::string& name() const = 0;  // the file, for messages
};

// A trajectory held in memory (the text format, tests, the simulator).
class EpochTrajectory final : public Trajectory {
 public:
  EpochTrajectory(std::string name, std::vector<TrajectoryEpoch> epochs,
                  std::vector<int> lines = {})
      : name_(std::move(name)), epochs_(std::move(epochs)), lines_(std::move(lines)) {}
  std::size_t size() const override { return epochs_.size(); }
  double time_s(std::size_t i) const override { return epochs_[i].t_s; }
  TrajectoryEpoch epoch(std::size_t i) const override { return epochs_[i]; }
  std::string describe(std::size_t i) const override {
    return lines_.empty() ? "epoch " + std::to_string(i + 1) : "line " + std::to_string(lines_[i]);
  }
  const std::string& name() const override { return name_; }

 private:
  std::string name_;
  std::vector<TrajectoryEpoch> epochs_;
  std::vector<int> lines_;
};

}  // namespace alidade::models
