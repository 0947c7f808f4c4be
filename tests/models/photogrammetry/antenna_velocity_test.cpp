// The antenna velocity of a photo from the GPS epochs of its strip
// neighbours (models/observations/gps_observation.hpp), which the GPS/IMU
// orientation and the problem builder both take, on a hand-built strip whose
// velocities follow by hand.
#include "alidade/models/observations/gps_observation.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using namespace alidade;

namespace {

// One strip of photos listed out of time order (t = 20, 0, 30, 10 s) with
// GPS positions x = 60 t, y = 100 - 2 t, z = 1000 (+5 m for the photo at
// 30 s, whose height is not observed), and a photo in no strip.
models::Block strip_block() {
  models::Block block;
  block.strips.push_back({});
  const double times_s[4] = {20, 0, 30, 10};
  for (int p = 0; p < 4; ++p) {
    models::Photo photo;
    photo.id = std::to_string(p);
    photo.strip = 0;
    photo.t_s = times_s[p];
    block.photos.push_back(photo);
    models::GpsObservation gps;
    gps.photo = p;
    gps.position_m = {60 * times_s[p], 100 - 2 * times_s[p], times_s[p] == 30 ? 1005.0 : 1000.0};
    if (times_s[p] == 30) gps.observed = {true, true, false};
    block.gps.push_back(gps);
  }
  models::Photo alone;
  alone.id = "alone";
  alone.t_s = 40;
  block.photos.push_back(alone);
  models::GpsObservation gps;
  gps.photo = 4;
  block.gps.push_back(gps);
  return block;
}

Eigen::Vector3d velocity(const models::Block& block, int photo) {
  const std::vector<int> gps_of_photo = models::gps_observation_of_photo(block);
  return models::antenna_velocity_m_s(block, photo, gps_of_photo,
                                      models::photos_of_strip_in_time_order(block));
}

}  // namespace

TEST_CASE("antenna velocity: photos of a strip in time order, GPS observation of each photo",
          "[antenna velocity]") {
  const models::Block block = strip_block();
  const auto strips = models::photos_of_strip_in_time_order(block);
  REQUIRE(strips.size() == 1);
  CHECK(strips[0] == std::vector<int>{1, 3, 0, 2});
  CHECK(models::gps_observation_of_photo(block) == std::vector<int>{0, 1, 2, 3, 4});
}

TEST_CASE("antenna velocity: central difference of the neighbours' GPS positions",
          "[antenna velocity]") {
  const models::Block block = strip_block();
  // t = 10 s between 0 and 20 s: (1200 - 0, 60 - 100, 0) / 20. Exact in
  // binary floating point: the positions and 20 s are small integers.
  CHECK(velocity(block, 3) == Eigen::Vector3d(60, -2, 0));
  // t = 20 s between 10 and 30 s; the height is not observed at 30 s.
  CHECK(velocity(block, 0) == Eigen::Vector3d(60, -2, 0));
  // t = 0 s, the strip's first: itself and the photo at 10 s.
  CHECK(velocity(block, 1) == Eigen::Vector3d(60, -2, 0));
}

TEST_CASE("antenna velocity: a given v= wins, a photo in no strip has none", "[antenna velocity]") {
  models::Block block = strip_block();
  block.photos[3].velocity_m_s = Eigen::Vector3d(1, 2, 3);
  CHECK(velocity(block, 3) == Eigen::Vector3d(1, 2, 3));
  CHECK(velocity(block, 4) == Eigen::Vector3d::Zero());
  block.gps.erase(block.gps.begin() + 1);  // the photo at 0 s loses its GPS
  CHECK(velocity(block, 1) == Eigen::Vector3d::Zero());
}
