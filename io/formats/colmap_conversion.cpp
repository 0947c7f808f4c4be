// COLMAP's cameras, poses and pixels in alidade's conventions (colmap_conversion.hpp).
#include "alidade/io/formats/colmap_conversion.hpp"

#include "alidade/models/geometry/rotation.hpp"

#include <fmt/core.h>

#include <cmath>

namespace alidade::io {
namespace {

constexpr int kFitGridSide = 21;

const Eigen::Matrix3d kColmapToAlidadeAxes = Eigen::Vector3d(1, -1, -1).asDiagonal();

// The measured grid over the W x H format in COLMAP's normalised axes.
std::vector<Eigen::Vector2d> normalised_format_grid(double width, double height, double fx,
                                                    double fy, double cx, double cy) {
  std::vector<Eigen::Vector2d> grid = models::rectangle_grid(0, width, 0, height, kFitGridSide);
  for (Eigen::Vector2d& p : grid) p = {(p.x() - cx) / fx, (p.y() - cy) / fy};
  return grid;
}

// fx, fy, cx, cy and the distortion of any supported model.
struct Intrinsics {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  models::ColmapDistortion distortion;
  bool tangential = false;
};

Intrinsics intrinsics(const ColmapCamera& camera) {
  const std::vector<double>& p = camera.params;
  Intrinsics in;
  if (camera.model == "PINHOLE" || camera.model == "OPENCV") {
    in = {p[0], p[1], p[2], p[3], {}, camera.model == "OPENCV"};
    if (in.tangential) in.distortion = {p[4], p[5], p[6], p[7]};
    return in;
  }
  in = {p[0], p[0], p[1], p[2], {}, false};
  if (camera.model == "SIMPLE_RADIAL") in.distortion.k1 = p[3];
  if (camera.model == "RADIAL") in.distortion = {p[3], p[4], 0, 0};
  return in;
}

bool has_distortion(const models::ColmapDistortion& d) {
  return d.k1 != 0 || d.k2 != 0 || d.p1 != 0 || d.p2 != 0;
}

}  // namespace

Eigen::Vector2d ColmapPixelFrame::image_m(const Eigen::Vector2d& pixel) const {
  return {(pixel.x() - width_px / 2) * pixel_x_m, (height_px / 2 - pixel.y()) * pixel_y_m};
}

Eigen::Vector2d ColmapPixelFrame::pixel(const Eigen::Vector2d& image_m) const {
  return {image_m.x() / pixel_x_m + width_px / 2, height_px / 2 - image_m.y() / pixel_y_m};
}

ConvertedCamera camera_from_colmap(const ColmapCamera& camera, double pixel_m,
                                   const models::SourceLocation& where) {
  const Intrinsics in = intrinsics(camera);
  ConvertedCamera out;
  out.frame = {static_cast<double>(camera.width), static_cast<double>(camera.height), pixel_m,
               pixel_m * in.fx / in.fy};
  models::Camera& c = out.camera;
  c.id = std::to_string(camera.id);
  c.c = in.fx * pixel_m;
  const Eigen::Vector2d principal = out.frame.image_m({in.cx, in.cy});
  c.x0 = principal.x();
  c.y0 = principal.y();
  if (!has_distortion(in.distortion)) return out;
  const auto fitted = models::brown_from_colmap(
      in.distortion,
      normalised_format_grid(out.frame.width_px, out.frame.height_px, in.fx, in.fy, in.cx, in.cy),
      in.tangential);
  if (!fitted)
    throw models::InputError(where,
                             fmt::format("camera {}: its {} distortion cannot be inverted over "
                                         "the {} x {} pixel format",
                                         camera.id, camera.model, camera.width, camera.height));
  const models::BrownNormalised& b = fitted->brown;
  c.k1 = b.k1 / std::pow(c.c, 2);
  c.k2 = b.k2 / std::pow(c.c, 4);
  c.k3 = b.k3 / std::pow(c.c, 6);
  c.p1 = b.p1 / c.c;
  c.p2 = b.p2 / c.c;
  out.fit_px = models::DistortionFit{fitted->fit.rms * in.fx, fitted->fit.largest * in.fx};
  return out;
}

ExportedCamera camera_to_colmap(const models::Camera& camera, const ColmapPixelFrame& frame) {
  const double f = camera.c / frame.pixel_x_m;
  const Eigen::Vector2d principal = frame.pixel({camera.x0, camera.y0});
  ExportedCamera out;
  out.camera.width = static_cast<std::uint64_t>(std::llround(frame.width_px));
  out.camera.height = static_cast<std::uint64_t>(std::llround(frame.height_px));
  const bool distorted =
      camera.k1 != 0 || camera.k2 != 0 || camera.k3 != 0 || camera.p1 != 0 || camera.p2 != 0;
  if (!distorted) {
    out.camera.model = "SIMPLE_PINHOLE";
    out.camera.params = {f, principal.x(), principal.y()};
    return out;
  }
  const double c = camera.c;
  const models::BrownNormalised brown{camera.k1 * c * c, camera.k2 * std::pow(c, 4),
                                      camera.k3 * std::pow(c, 6), camera.p1 * c, camera.p2 * c};
  const models::ColmapFromBrown fitted = models::colmap_from_brown(
      brown,
      normalised_format_grid(frame.width_px, frame.height_px, f, f, principal.x(), principal.y()));
  const models::ColmapDistortion& d = fitted.distortion;
  out.camera.model = "OPENCV";
  out.camera.params = {f, f, principal.x(), principal.y(), d.k1, d.k2, d.p1, d.p2};
  out.fit_px = models::DistortionFit{fitted.fit.rms * f, fitted.fit.largest * f};
  return out;
}

std::array<double, 6> eo_from_colmap(const Eigen::Quaterniond& rotation_camera_from_world,
                                     const Eigen::Vector3d& translation) {
  const Eigen::Matrix3d r_cw = rotation_camera_from_world.normalized().toRotationMatrix();
  const Eigen::Matrix3d r = r_cw.transpose() * kColmapToAlidadeAxes;
  const Eigen::Vector3d centre = -r_cw.transpose() * translation;
  const Eigen::Vector3d opk = models::opk_from_rotation(r);
  return {centre.x(), centre.y(), centre.z(), opk.x(), opk.y(), opk.z()};
}

std::pair<Eigen::Quaterniond, Eigen::Vector3d> colmap_from_eo(const std::array<double, 6>& eo) {
  const Eigen::Matrix3d r = models::rotation_opk({eo[3], eo[4], eo[5]});
  const Eigen::Matrix3d r_cw = kColmapToAlidadeAxes * r.transpose();
  Eigen::Quaterniond q(r_cw);
  if (q.w() < 0) q.coeffs() = -q.coeffs();  // COLMAP's convention: qw >= 0
  return {q, -r_cw * Eigen::Vector3d(eo[0], eo[1], eo[2])};
}

}  // namespace alidade::io
