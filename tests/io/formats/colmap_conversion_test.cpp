// Tests of io/formats/colmap_conversion: a world point projected by COLMAP's
// camera model (colmap_project, COLMAP's own formulas) lands, converted to
// alidade's image coordinates, where alidade's collinearity model
// (models/observations/image_observation.hpp) with the converted camera and
// pose puts it; exactly for the pinhole models (also with fx != fy), within
// the distortion fit's reported misfit for the radial and OPENCV models.
#include "alidade/io/formats/colmap_conversion.hpp"
#include "alidade/io/formats/colmap_export.hpp"

#include "alidade/models/observations/image_observation.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include <random>

namespace {

using alidade::io::ColmapCamera;
using alidade::io::ColmapImage;
using alidade::io::ConvertedCamera;

constexpr double kPixelM = 4.6e-6;

// A pose looking roughly down at the origin from 500 m, tilted a little.
ColmapImage tilted_image() {
  ColmapImage image;
  const Eigen::Matrix3d down = Eigen::Vector3d(1, -1, -1).asDiagonal();  // COLMAP z = -world z
  const Eigen::Matrix3d tilt = (Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX()) *
                                Eigen::AngleAxisd(-0.03, Eigen::Vector3d::UnitY()) *
                                Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()))
                                   .toRotationMatrix();
  const Eigen::Matrix3d r_cw = tilt * down;
  image.rotation_camera_from_world = Eigen::Quaterniond(r_cw);
  image.translation = -r_cw * Eigen::Vector3d(20, -10, 500);
  return image;
}

// alidade's collinearity residual (m) of the measured point for the world point.
Eigen::Vector2d collinearity_residual_m(const ConvertedCamera& converted, const ColmapImage& image,
                                        const Eigen::Vector3d& world,
                                        const Eigen::Vector2d& measured_m) {
  const std::array<double, 6> eo =
      alidade::io::eo_from_colmap(image.rotation_camera_from_world, image.translation);
  const alidade::models::Camera& c = converted.camera;
  const double calibration[8] = {c.c, c.x0, c.y0, c.k1, c.k2, c.k3, c.p1, c.p2};
  const double* blocks[3] = {eo.data(), world.data(), calibration};
  alidade::models::ImageObservationModel<alidade::models::BrownCalibration> model(
      alidade::models::Frame{}, {});
  Eigen::Vector2d residual;
  REQUIRE(model.evaluate(measured_m.data(), blocks, residual.data(), nullptr));
  return residual;
}

// Largest |residual| in pixels over world points seen across the format.
double largest_disagreement_px(const ColmapCamera& camera, const ConvertedCamera& converted) {
  const ColmapImage image = tilted_image();
  std::mt19937 random(7);
  std::uniform_real_distribution<double> across(-200, 200), height(-20, 40);
  double largest = 0;
  int seen = 0;
  for (int i = 0; i < 400; ++i) {
    const Eigen::Vector3d world(20 + across(random), -10 + across(random), height(random));
    const auto pixel = alidade::io::colmap_project(camera, image, world);
    REQUIRE(pixel);
    if (pixel->x() < 0 || pixel->y() < 0 || pixel->x() > double(camera.width) ||
        pixel->y() > double(camera.height))
      continue;
    ++seen;
    const Eigen::Vector2d residual =
        collinearity_residual_m(converted, image, world, converted.frame.image_m(*pixel));
    largest = std::max({largest, std::abs(residual.x()) / converted.frame.pixel_x_m,
                        std::abs(residual.y()) / converted.frame.pixel_y_m});
  }
  REQUIRE(seen > 100);  // the points cover the format
  return largest;
}

ColmapCamera camera(const std::string& model, std::vector<double> params) {
  return {1, model, 3000, 2000, std::move(params)};
}

}  // namespace

TEST_CASE("colmap conversion: pinhole cameras project like alidade's collinearity", "[colmap]") {
  // Exact models: only rounding remains (1e-6 px is far above the ~1e-9 px
  // of double arithmetic on coordinates of a few thousand pixels).
  for (const ColmapCamera& c : {camera("SIMPLE_PINHOLE", {2400, 1510.3, 990.2}),
                                camera("PINHOLE", {2400, 2412, 1490.7, 1004.1})}) {
    const ConvertedCamera converted = alidade::io::camera_from_colmap(c, kPixelM, {});
    CHECK_FALSE(converted.fit_px);
    CHECK(largest_disagreement_px(c, converted) < 1e-6);
  }
}

TEST_CASE("colmap conversion: distorted cameras agree within the reported fit", "[colmap]") {
  for (const ColmapCamera& c :
       {camera("SIMPLE_RADIAL", {2400, 1510.3, 990.2, -0.04}),
        camera("RADIAL", {2400, 1510.3, 990.2, -0.06, 0.02}),
        camera("OPENCV", {2400, 2405, 1490.7, 1004.1, -0.05, 0.01, 4e-4, -3e-4})}) {
    const ConvertedCamera converted = alidade::io::camera_from_colmap(c, kPixelM, {});
    REQUIRE(converted.fit_px);
    INFO(c.model << " fit RMS " << converted.fit_px->rms << " px, largest "
                 << converted.fit_px->largest << " px");
    // The fit is a fit: its misfit on the grid is not zero. These lenses
    // distort the format's corners (normalised radius 0.75) by 40 to 50 px;
    // the Brown series absorbs all but a fifth of a pixel of that.
    CHECK(converted.fit_px->largest < 0.2);
    // Between the grid points the misfit varies smoothly: allow it 1.5 times
    // its largest grid value, plus the 1e-6 px of rounding.
    CHECK(largest_disagreement_px(c, converted) < 1.5 * converted.fit_px->largest + 1e-6);
  }
}

TEST_CASE("colmap conversion: a pose goes to alidade's exterior orientation and back", "[colmap]") {
  const ColmapImage image = tilted_image();
  const std::array<double, 6> eo =
      alidade::io::eo_from_colmap(image.rotation_camera_from_world, image.translation);
  // The projection centre is where COLMAP's camera centre -R^T t is.
  CHECK(eo[0] == Approx(20).margin(1e-9));
  CHECK(eo[1] == Approx(-10).margin(1e-9));
  CHECK(eo[2] == Approx(500).margin(1e-9));
  const auto [q, t] = alidade::io::colmap_from_eo(eo);
  CHECK(q.angularDistance(image.rotation_camera_from_world) < 1e-12);
  CHECK((t - image.translation).norm() < 1e-9);  // m, at 500 m: rounding only
}

TEST_CASE("colmap conversion: an alidade camera exported to COLMAP projects alike", "[colmap]") {
  alidade::models::Camera brown;
  brown.c = 2400 * kPixelM;
  brown.x0 = 12 * kPixelM;
  brown.y0 = -7 * kPixelM;
  brown.k1 = 0.04 / (brown.c * brown.c);  // 4 % at the normalised radius 1
  brown.p1 = 2e-4 / brown.c;
  const alidade::io::ColmapPixelFrame frame{3000, 2000, kPixelM, kPixelM};
  const alidade::io::ExportedCamera exported = alidade::io::camera_to_colmap(brown, frame);
  REQUIRE(exported.camera.model == "OPENCV");
  REQUIRE(exported.fit_px);
  CHECK(exported.fit_px->largest < 0.2);  // px, 40 px of distortion in the corners
  ConvertedCamera as_alidade{brown, frame, std::nullopt};
  CHECK(largest_disagreement_px(exported.camera, as_alidade) <
        1.5 * exported.fit_px->largest + 1e-6);
}
