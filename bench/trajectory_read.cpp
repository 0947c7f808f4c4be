// Trajectory reading benchmark: opens a large SBET file (memory-mapped,
// every record checked: finite values, latitude, increasing time) and
// interpolates it at exposure times (models/trajectory/), giving each
// exposure's antenna position in UTM and its attitude, as the `trajectory`
// record does.
//
// Without SBET it writes a synthetic trajectory of EPOCHS records (default
// 10^7: 13.9 hours at 200 Hz, 1.36 GB) into a temporary directory (removed
// afterwards): a flight back and forth along 40 km east-west at up to 60 m/s
// over 41.5 N 2 E with sinusoidal height, roll, pitch and heading, written
// in blocks of 65536 records.
// It then opens the file and interpolates at EXPOSURES times (default 10^4,
// spread evenly over the span) RUNS times (default 5) and prints each wall
// time, split into open (check) and interpolation, and the medians.
//
// Usage: trajectory_read [--epochs N] [--exposures M] [--runs R] [SBET]
#include "alidade/io/formats/sbet_file.hpp"
#include "alidade/models/trajectory/trajectory_frame.hpp"
#include "alidade/models/trajectory/trajectory_lookup.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kDeg = std::numbers::pi / 180;
constexpr double kPeriodS = 20000.0 / 60;

void write_synthetic(const std::filesystem::path& path, long epochs) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) throw std::runtime_error("cannot write " + path.string());
  std::vector<double> buffer;
  buffer.reserve(65536 * alidade::io::kSbetValuesPerRecord);
  const double lat = 41.5 * kDeg, radius = 6378137.0 * std::cos(lat);
  for (long i = 0; i < epochs; ++i) {
    const double t = 300000.0 + static_cast<double>(i) / 200;
    const double s = t - 300000.0;
    const std::array<double, 17> r{
        t, lat,
        // east = 20 km sin(s / T), T = 20000 / 60 s: v_E = 60 cos(s / T) = -vy
        2 * kDeg + 20000 * std::sin(s / kPeriodS) / radius, 1500 + std::sin(s / 30), 0,
        -60 * std::cos(s / kPeriodS), std::cos(s / 30) / 30, 2 * kDeg * std::sin(s / 7),
        1 * kDeg * std::cos(s / 11),
        std::remainder(90 * kDeg + 3 * kDeg * std::sin(s / 13), 2 * std::numbers::pi), 0, 0, 0, 0,
        0, 0, 0};
    buffer.insert(buffer.end(), r.begin(), r.end());
    if (buffer.size() == buffer.capacity() || i + 1 == epochs) {
      if (std::fwrite(buffer.data(), sizeof(double), buffer.size(), file) != buffer.size())
        throw std::runtime_error("cannot write " + path.string());
      buffer.clear();
    }
  }
  std::fclose(file);
}

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

struct Run {
  double open_s, interpolate_s;
  double checksum;  // keeps the interpolation from being optimised away
};

Run run_once(const std::filesystem::path& path, int exposures) {
  const Clock::time_point start = Clock::now();
  const alidade::io::SbetFile sbet(path, path.string());
  const double open_s = seconds_since(start);
  alidade::models::Frame utm;
  utm.kind = alidade::models::FrameKind::utm;
  utm.utm_zone = 31;
  const double t0 = sbet.time_s(0), span = sbet.time_s(sbet.size() - 1) - t0;
  double checksum = 0;
  const Clock::time_point interpolation = Clock::now();
  for (int k = 0; k < exposures; ++k) {
    const double t = t0 + span * (k + 0.37) / exposures;
    const auto at = alidade::models::state_at_time(sbet, t, 0.1);
    const Eigen::Vector3d p = alidade::models::frame_from_ecef(utm, at.state.p_ecef_m);
    const Eigen::Vector3d v =
        alidade::models::frame_velocity(utm, at.state.p_ecef_m, at.state.v_ecef_m_s);
    checksum += p.x() + v.x() + at.state.rph_rad.z();
  }
  return {open_s, seconds_since(interpolation), checksum};
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  long epochs = 10'000'000;
  int exposures = 10'000, runs = 5;
  std::string sbet;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--epochs" && i + 1 < argc)
      epochs = std::stol(argv[++i]);
    else if (arg == "--exposures" && i + 1 < argc)
      exposures = std::stoi(argv[++i]);
    else if (arg == "--runs" && i + 1 < argc)
      runs = std::stoi(argv[++i]);
    else
      sbet = arg;
  }
  std::filesystem::path directory;
  std::filesystem::path path = sbet;
  if (sbet.empty()) {
    directory = std::filesystem::temp_directory_path() /
                ("alidade-trajectory-bench-" + std::to_string(std::random_device{}()));
    std::filesystem::create_directories(directory);
    path = directory / "bench.sbet";
    const Clock::time_point start = Clock::now();
    write_synthetic(path, epochs);
    fmt::print("wrote {} epochs ({:.2f} GB) in {:.2f} s\n", epochs,
               static_cast<double>(std::filesystem::file_size(path)) / 1e9, seconds_since(start));
  }
  std::vector<double> open_s, interpolate_s, total_s;
  for (int r = 0; r < runs; ++r) {
    const Run run = run_once(path, exposures);
    fmt::print("run {}: open and check {:.3f} s, {} exposures {:.4f} s, total {:.3f} s ({:.6g})\n",
               r + 1, run.open_s, exposures, run.interpolate_s, run.open_s + run.interpolate_s,
               run.checksum);
    open_s.push_back(run.open_s);
    interpolate_s.push_back(run.interpolate_s);
    total_s.push_back(run.open_s + run.interpolate_s);
  }
  const double size_gb = static_cast<double>(std::filesystem::file_size(path)) / 1e9;
  fmt::print(
      "median: open and check {:.3f} s ({:.2f} GB/s, {:.1f} M epochs/s), "
      "interpolation {:.4f} s ({:.1f} us per exposure), total {:.3f} s\n",
      median(open_s), size_gb / median(open_s),
      static_cast<double>(std::filesystem::file_size(path) / alidade::io::kSbetRecordBytes) / 1e6 /
          median(open_s),
      median(interpolate_s), 1e6 * median(interpolate_s) / exposures, median(total_s));
  if (!directory.empty()) std::filesystem::remove_all(directory);
  return 0;
}
