// Memory-mapped SBET reading and writing (see sbet_file.hpp).
#include "alidade/io/formats/sbet_file.hpp"

#include "alidade/io/files/atomic_file.hpp"
#include "alidade/models/input_error.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <numbers>
#include <ostream>

namespace alidade::io {

static_assert(std::endian::native == std::endian::little,
              "the SBET reader maps little-endian doubles directly");

namespace {

[[noreturn]] void fail_file(const std::string& name, const std::string& message) {
  throw models::InputError({}, name + ": " + message);
}

}  // namespace

SbetFile::SbetFile(const std::filesystem::path& path, std::string name) : name_(std::move(name)) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) fail_file(name_, "cannot open the SBET trajectory (missing or unreadable)");
  struct stat info {};
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
    ::close(fd);
    fail_file(name_, "not a regular file");
  }
  bytes_ = static_cast<std::size_t>(info.st_size);
  if (bytes_ % kSbetRecordBytes != 0) {
    ::close(fd);
    fail_file(name_, "size " + std::to_string(bytes_) + " bytes is not a whole number of " +
                         std::to_string(kSbetRecordBytes) + "-byte records: record " +
                         std::to_string(bytes_ / kSbetRecordBytes + 1) +
                         " is truncated (not an SBET file, or cut short)");
  }
  records_ = bytes_ / kSbetRecordBytes;
  if (records_ < 2) {
    ::close(fd);
    fail_file(name_,
              "an SBET trajectory needs at least 2 records, found " + std::to_string(records_));
  }
  void* mapped = ::mmap(nullptr, bytes_, PROT_READ, MAP_PRIVATE, fd, 0);
  ::close(fd);
  if (mapped == MAP_FAILED) fail_file(name_, "cannot memory-map the SBET trajectory");
  ::madvise(mapped, bytes_, MADV_SEQUENTIAL);
  data_ = static_cast<const unsigned char*>(mapped);
  try {
    validate();
  } catch (...) {
    ::munmap(mapped, bytes_);
    throw;
  }
  ::madvise(mapped, bytes_, MADV_RANDOM);
}

SbetFile::~SbetFile() {
  if (data_) ::munmap(const_cast<unsigned char*>(data_), bytes_);
}

double SbetFile::value(std::size_t record, std::size_t column) const {
  double v;
  std::memcpy(&v, data_ + record * kSbetRecordBytes + column * sizeof(double), sizeof v);
  return v;
}

std::string SbetFile::describe(std::size_t i) const {
  return "record " + std::to_string(i + 1) + " (byte " + std::to_string(i * kSbetRecordBytes) + ")";
}

void SbetFile::validate() const {
  static constexpr std::array<const char*, kSbetValuesPerRecord> kNames{
      "time",           "latitude",       "longitude",      "height",         "velocity x",
      "velocity y",     "velocity z",     "roll",           "pitch",          "platform heading",
      "wander angle",   "acceleration x", "acceleration y", "acceleration z", "angular rate x",
      "angular rate y", "angular rate z"};
  double previous = -INFINITY;
  for (std::size_t r = 0; r < records_; ++r) {
    std::array<double, kSbetValuesPerRecord> v;
    std::memcpy(v.data(), data_ + r * kSbetRecordBytes, kSbetRecordBytes);
    for (std::size_t c = 0; c < v.size(); ++c)
      if (!std::isfinite(v[c]))
        fail_file(name_, describe(r) + ": " + kNames[c] + " is not a finite number (" +
                             std::to_string(v[c]) + ")");
    if (std::abs(v[1]) > std::numbers::pi / 2)
      fail_file(name_, describe(r) + ": latitude " + std::to_string(v[1]) +
                           " rad is beyond +-pi/2 (degrees instead of radians?)");
    if (!(v[0] > previous))
      fail_file(name_, describe(r) + ": time " + std::to_string(v[0]) +
                           " s does not follow the previous record's " + std::to_string(previous) +
                           " s (times out of order)");
    previous = v[0];
  }
}

models::TrajectoryEpoch SbetFile::epoch(std::size_t i) const {
  std::array<double, kSbetValuesPerRecord> v;
  std::memcpy(v.data(), data_ + i * kSbetRecordBytes, kSbetRecordBytes);
  models::TrajectoryEpoch e;
  e.t_s = v[0];
  e.position = {v[1], v[2], v[3]};
  const double cw = std::cos(v[10]), sw = std::sin(v[10]);
  e.v_ned_m_s = Eigen::Vector3d(v[4] * cw - v[5] * sw, -v[4] * sw - v[5] * cw, -v[6]);
  e.rph_rad = {v[7], v[8], v[9] - v[10]};
  return e;
}

void write_sbet_file(const std::filesystem::path& path,
                     std::span<const models::TrajectoryEpoch> epochs, double wander_rad) {
  const double cw = std::cos(wander_rad), sw = std::sin(wander_rad);
  write_file_atomically(path, [&](std::ostream& out) {
    for (const models::TrajectoryEpoch& e : epochs) {
      const Eigen::Vector3d v = e.v_ned_m_s.value_or(Eigen::Vector3d::Zero());
      // The wander rotation of sbet_file.hpp is its own inverse.
      const std::array<double, kSbetValuesPerRecord> record{
          e.t_s,
          e.position.lat_rad,
          e.position.lon_rad,
          e.position.h_m,
          v.x() * cw - v.y() * sw,
          -v.x() * sw - v.y() * cw,
          -v.z(),
          e.rph_rad.x(),
          e.rph_rad.y(),
          std::remainder(e.rph_rad.z() + wander_rad, 2 * std::numbers::pi),
          wander_rad,
          0,
          0,
          0,
          0,
          0,
          0};
      out.write(reinterpret_cast<const char*>(record.data()), kSbetRecordBytes);
    }
  });
}

}  // namespace alidade::io
