// System-test support: a close-range block with known truth and no datum.
//
// 40 points spread over a 3 m x 3 m x 1 m object about the origin (frame
// local, metres), seen by 8 photos on a ring of radius 6 m at heights 1.5 m
// and 2.5 m, each pointing at the object's centre and rolled by 0 or 90
// degrees in turn (convergent and rolled images, so that a self-calibration
// separates c, x0, y0 from the exterior orientation); a 50 mm camera with a
// principal point of some micrometres. Only image observations: the datum
// is free along the 7 similarity directions. The image points are the
// collinearity model at the truth plus N(0, sigma^2) noise, sigma = 2 um;
// the given orientations and points are the truth plus a few centimetres
// and a few tenths of a degree, as approximations are.
#pragma once

#include "alidade/models/block.hpp"
#include "alidade/models/geometry/rotation.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>
#include <random>
#include <string>

namespace alidade::testing {

constexpr double kCloseRangeImageSigma_m = 2e-6;

inline Eigen::Matrix3d looking_at(const Eigen::Vector3d& centre, const Eigen::Vector3d& target,
                                  double roll_rad) {
  // Camera axes in the object frame: z opposite to the viewing direction
  // (the camera looks along -z), x horizontal.
  const Eigen::Vector3d z = (centre - target).normalized();
  const Eigen::Vector3d x = Eigen::Vector3d::UnitZ().cross(z).normalized();
  Eigen::Matrix3d r;
  r << x, z.cross(x), z;
  return r * models::rotation_z(roll_rad);
}

inline models::Block close_range_block(bool self_calibration, unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  models::Block block;
  block.title = "close-range free network";
  block.frame.kind = models::FrameKind::local;
  models::Camera camera;
  camera.id = "cam";
  camera.c = 0.05;
  camera.x0 = 1.2e-5;
  camera.y0 = -0.8e-5;
  block.cameras.push_back(camera);
  models::Mount mount;
  mount.id = "m1";
  mount.camera = 0;
  block.mounts.push_back(mount);
  block.sigmas.image_m = Eigen::Vector2d::Constant(kCloseRangeImageSigma_m);
  std::vector<Eigen::Vector3d> truth;
  for (int q = 0; q < 40; ++q) {
    truth.emplace_back(1.5 * uniform(rng), 1.5 * uniform(rng), 0.5 + 0.5 * uniform(rng));
    models::Point point;
    point.id = std::string("p").append(std::to_string(q));
    point.approx = truth.back() + 0.02 * Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng));
    block.points.push_back(point);
  }
  for (int p = 0; p < 8; ++p) {
    const double azimuth = 2 * std::numbers::pi * p / 8;
    const Eigen::Vector3d centre(6 * std::cos(azimuth), 6 * std::sin(azimuth), p % 2 ? 2.5 : 1.5);
    const Eigen::Matrix3d r =
        looking_at(centre, Eigen::Vector3d(0, 0, 0.5), p % 2 ? std::numbers::pi / 2 : 0.0);
    const Eigen::Vector3d opk = models::opk_from_rotation(r);
    models::Photo photo;
    photo.id = std::string("P").append(std::to_string(p));
    photo.mount = 0;
    const double deg = std::numbers::pi / 180;
    photo.eo =
        std::array<double, 6>{centre.x() + 0.03 * gauss(rng),   centre.y() + 0.03 * gauss(rng),
                              centre.z() + 0.03 * gauss(rng),   opk.x() + 0.2 * deg * gauss(rng),
                              opk.y() + 0.2 * deg * gauss(rng), opk.z() + 0.2 * deg * gauss(rng)};
    block.photos.push_back(photo);
    for (int q = 0; q < 40; ++q) {
      const Eigen::Vector3d u = r.transpose() * (truth[q] - centre);
      models::ImageObservation image;
      image.photo = p;
      image.point = q;
      image.xy_m = Eigen::Vector2d(camera.x0 - camera.c * u.x() / u.z(),
                                   camera.y0 - camera.c * u.y() / u.z()) +
                   kCloseRangeImageSigma_m * Eigen::Vector2d(gauss(rng), gauss(rng));
      block.images.push_back(image);
    }
  }
  if (self_calibration)
    for (const char* name : {"camera.cam.c", "camera.cam.x0", "camera.cam.y0"})
      block.estimates.push_back({name, std::nullopt, {}});
  return block;
}

}  // namespace alidade::testing
