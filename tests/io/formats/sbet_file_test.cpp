// The SBET reader (io/formats/sbet_file.hpp): records written byte by byte
// here, read back value by value with the wander-frame velocities and the
// true heading worked out by hand; the writer against the reader; and
// malformed files (truncated, NaN, times out of order, degrees for radians,
// missing) naming the file and the record.
#include "alidade/io/formats/sbet_file.hpp"

#include "alidade/models/input_error.hpp"
#include "io/formats/scratch_directory.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <vector>

using namespace alidade;

namespace {

constexpr double kDeg = std::numbers::pi / 180;
using RawRecord = std::array<double, 17>;

RawRecord raw(double t, double wander_rad) {
  // time, lat, lon, h, vx, vy, vz, roll, pitch, platform heading, wander, 6 unused
  return {t,          41.5 * kDeg, 2.0 * kDeg, 1650.0, 30.0, -40.0, 1.5,  1 * kDeg, -2 * kDeg,
          100 * kDeg, wander_rad,  0.1,        0.2,    9.8,  0.01,  0.02, 0.03};
}

void write_raw(const std::filesystem::path& path, const std::vector<RawRecord>& records,
               std::size_t extra_bytes = 0) {
  std::ofstream out(path, std::ios::binary);
  for (const RawRecord& r : records)
    out.write(reinterpret_cast<const char*>(r.data()), sizeof(RawRecord));
  const std::vector<char> extra(extra_bytes, 0);
  out.write(extra.data(), static_cast<std::streamsize>(extra.size()));
}

std::string error_of(const std::filesystem::path& path) {
  try {
    io::SbetFile file(path, "flight.sbet");
  } catch (const models::InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("sbet: records read value by value, wander frame resolved", "[trajectory][sbet]") {
  const testing::ScratchDirectory dir("sbet");
  const std::filesystem::path path = dir.path() / "flight.sbet";
  write_raw(path, {raw(381200.0, 0.0), raw(381200.005, 90 * kDeg), raw(381200.010, 30 * kDeg)});
  const io::SbetFile sbet(path, "flight.sbet");
  REQUIRE(sbet.size() == 3);
  CHECK(sbet.time_s(1) == 381200.005);
  // w = 0: x north, y west, z up, so v_N = vx = 30, v_E = -vy = 40, v_D = -vz = -1.5.
  const models::TrajectoryEpoch e0 = sbet.epoch(0);
  CHECK(e0.position.lat_rad == 41.5 * kDeg);
  CHECK(e0.position.h_m == 1650.0);
  CHECK((*e0.v_ned_m_s - Eigen::Vector3d(30, 40, -1.5)).norm() < 1e-12);
  CHECK(std::abs(e0.rph_rad.z() - 100 * kDeg) < 1e-15);
  // w = 90 deg: x points west, y south: v_N = -vy = 40, v_E = -vx = -30;
  // true heading 100 - 90 = 10 deg.
  const models::TrajectoryEpoch e1 = sbet.epoch(1);
  CHECK((*e1.v_ned_m_s - Eigen::Vector3d(40, -30, -1.5)).norm() < 1e-12);
  CHECK(std::abs(e1.rph_rad.z() - 10 * kDeg) < 1e-15);
  CHECK(std::abs(e1.rph_rad.x() - 1 * kDeg) < 1e-15);
  CHECK(std::abs(e1.rph_rad.y() + 2 * kDeg) < 1e-15);
  // w = 30 deg: v_N = 30 cos 30 + 40 sin 30 = 45.98, v_E = -30 sin 30 + 40 cos 30 = 19.64.
  const models::TrajectoryEpoch e2 = sbet.epoch(2);
  CHECK(std::abs(e2.v_ned_m_s->x() - 45.980762113533) < 1e-9);
  CHECK(std::abs(e2.v_ned_m_s->y() - 19.641016151378) < 1e-9);
  CHECK(sbet.describe(2) == "record 3 (byte 272)");
}

TEST_CASE("sbet: the writer's files read back", "[trajectory][sbet]") {
  const testing::ScratchDirectory dir("sbet");
  std::vector<models::TrajectoryEpoch> epochs(2);
  epochs[0].t_s = 10;
  epochs[0].position = {0.7, 0.03, 900};
  epochs[0].v_ned_m_s = Eigen::Vector3d(-3, 59, 0.4);
  epochs[0].rph_rad = {0.01, -0.02, 3.1};  // near 180 deg: the platform heading wraps
  epochs[1] = epochs[0];
  epochs[1].t_s = 10.005;
  io::write_sbet_file(dir.path() / "w.sbet", epochs, 30 * kDeg);
  REQUIRE(std::filesystem::file_size(dir.path() / "w.sbet") == 2 * io::kSbetRecordBytes);
  const io::SbetFile sbet(dir.path() / "w.sbet", "w.sbet");
  const models::TrajectoryEpoch e = sbet.epoch(1);
  CHECK((*e.v_ned_m_s - *epochs[0].v_ned_m_s).norm() < 1e-12);
  CHECK(std::abs(std::remainder(e.rph_rad.z() - 3.1, 2 * std::numbers::pi)) < 1e-14);
  CHECK(e.position.lon_rad == 0.03);
}

TEST_CASE("sbet: malformed files name the file and the record", "[trajectory][sbet]") {
  const testing::ScratchDirectory dir("sbet");
  const std::filesystem::path path = dir.path() / "flight.sbet";
  SECTION("truncated") {
    write_raw(path, {raw(1, 0), raw(2, 0)}, 40);
    CHECK_THAT(error_of(path), Catch::Contains("flight.sbet") && Catch::Contains("record 3") &&
                                   Catch::Contains("truncated"));
  }
  SECTION("NaN") {
    RawRecord bad = raw(2, 0);
    bad[8] = std::numeric_limits<double>::quiet_NaN();
    write_raw(path, {raw(1, 0), bad});
    CHECK_THAT(error_of(path), Catch::Contains("record 2") && Catch::Contains("pitch"));
  }
  SECTION("times out of order") {
    write_raw(path, {raw(1, 0), raw(3, 0), raw(2, 0)});
    CHECK_THAT(error_of(path), Catch::Contains("record 3") && Catch::Contains("out of order"));
  }
  SECTION("degrees for radians") {
    RawRecord bad = raw(2, 0);
    bad[1] = 41.5;
    write_raw(path, {raw(1, 0), bad});
    CHECK_THAT(error_of(path), Catch::Contains("record 2") && Catch::Contains("latitude"));
  }
  SECTION("a single record") {
    write_raw(path, {raw(1, 0)});
    CHECK_THAT(error_of(path), Catch::Contains("at least 2 records"));
  }
  SECTION("missing") {
    CHECK_THAT(error_of(dir.path() / "none.sbet"),
               Catch::Contains("flight.sbet") && Catch::Contains("cannot open"));
  }
}
