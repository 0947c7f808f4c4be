// The Applanix smoothed best estimate of trajectory (SBET): a headerless
// binary file of records of 17 little-endian IEEE doubles (136 bytes):
//
//   0 time (GPS seconds of the week)   1 latitude (rad)   2 longitude (rad)
//   3 ellipsoidal height (m)           4..6 velocity x, y, z in the wander frame (m/s)
//   7 roll (rad)   8 pitch (rad)   9 platform heading (rad)   10 wander angle w (rad)
//   11..13 body accelerations x, y, z (m/s^2)   14..16 body angular rates x, y, z (rad/s)
//
// The wander frame is locally level; with w = 0 its x axis points north,
// y west and z up. So v_N = vx cos w - vy sin w, v_E = -vx sin w - vy cos w,
// v_D = -vz, and the true heading is the platform heading minus w.
//
// SbetFile memory-maps the file (no copy, no allocation per record) and
// checks every record when opened: the size a whole number of records, at
// least two records, every value finite, latitudes within +-pi/2 and times
// strictly increasing. Errors are models::InputError naming the file, the
// record (1-based) and its byte offset. Accelerations and angular rates are
// not used.
#pragma once

#include "alidade/models/trajectory/trajectory.hpp"

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>

namespace alidade::io {

inline constexpr std::size_t kSbetValuesPerRecord = 17;
inline constexpr std::size_t kSbetRecordBytes = kSbetValuesPerRecord * sizeof(double);

class SbetFile final : public models::Trajectory {
 public:
  // `name` names the file in messages (as the project gives it).
  SbetFile(const std::filesystem::path& path, std::string name);
  ~SbetFile() override;
  SbetFile(const SbetFile&) = delete;
  SbetFile& operator=(const SbetFile&) = delete;

  std::size_t size() const override { return records_; }
  double time_s(std::size_t i) const override { return value(i, 0); }
  models::TrajectoryEpoch epoch(std::size_t i) const override;
  std::string describe(std::size_t i) const override;
  const std::string& name() const override { return name_; }

 private:
  double value(std::size_t record, std::size_t column) const;
  void validate() const;

  std::string name_;
  const unsigned char* data_ = nullptr;
  std::size_t bytes_ = 0;
  std::size_t records_ = 0;
};

// Writes epochs (with their velocities; none is zero) as an SBET file with a
// constant wander angle, zero accelerations and angular rates, atomically.
void write_sbet_file(const std::filesystem::path& path,
                     std::span<const models::TrajectoryEpoch> epochs, double wander_rad);

}  // namespace alidade::io
