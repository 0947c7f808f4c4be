// An alidade block as a COLMAP sparse model (colmap_export.hpp).
#include "alidade/io/formats/colmap_export.hpp"

#include "alidade/models/input_error.hpp"

#include <fmt/core.h>

#include <cmath>

namespace alidade::io {
namespace {

// The smallest even W x H, centred on the origin, holding the observations of `camera`.
std::pair<std::uint64_t, std::uint64_t> observed_format_px(const models::Block& block, int camera,
                                                           double pixel_m) {
  double half_x = 1, half_y = 1;
  for (const models::ImageObservation& image : block.images) {
    const models::Photo& photo = block.photos[static_cast<size_t>(image.photo)];
    if (block.mounts[static_cast<size_t>(photo.mount)].camera != camera) continue;
    half_x = std::max(half_x, std::ceil(std::abs(image.xy_m.x()) / pixel_m));
    half_y = std::max(half_y, std::ceil(std::abs(image.xy_m.y()) / pixel_m));
  }
  return {2 * static_cast<std::uint64_t>(half_x), 2 * static_cast<std::uint64_t>(half_y)};
}

std::vector<ColmapPixelFrame> add_cameras(const models::Block& block,
                                          const ColmapExportOptions& options, ColmapExport& out) {
  std::vector<ColmapPixelFrame> frames;
  for (size_t i = 0; i < block.cameras.size(); ++i) {
    const models::Camera& camera = block.cameras[i];
    if (camera.calibration != models::CalibrationModel::brown)
      throw models::InputError(
          camera.where,
          "camera " + camera.id + ": only Brown cameras are exported to COLMAP, not Ebner's");
    const auto [width, height] = options.image_size_px.value_or(
        observed_format_px(block, static_cast<int>(i), options.pixel_m));
    frames.push_back({static_cast<double>(width), static_cast<double>(height), options.pixel_m,
                      options.pixel_m});
    ExportedCamera exported = camera_to_colmap(camera, frames.back());
    exported.camera.id = static_cast<std::uint32_t>(i + 1);
    out.model.cameras.push_back(exported.camera);
    out.cameras.push_back(std::move(exported));
  }
  return frames;
}

// The COLMAP id of every point that is exported (0: not exported).
std::vector<std::int64_t> add_points(const models::Block& block, ColmapModel& model) {
  std::vector<std::int64_t> ids(block.points.size(), 0);
  std::vector<bool> observed(block.points.size(), false);
  for (const models::ImageObservation& image : block.images)
    observed[static_cast<size_t>(image.point)] = true;
  for (size_t i = 0; i < block.points.size(); ++i) {
    const models::Point& point = block.points[i];
    if (point.kind == models::PointKind::check || !point.approx || !observed[i]) continue;
    ids[i] = static_cast<std::int64_t>(model.points.size()) + 1;
    ColmapPoint3D out;
    out.id = ids[i];
    out.xyz = *point.approx;
    model.points.push_back(out);
  }
  return ids;
}

void add_images(const models::Block& block, const std::vector<ColmapPixelFrame>& frames,
                const std::vector<std::int64_t>& point_ids, const ColmapExportOptions& options,
                ColmapModel& model) {
  std::vector<int> image_of_photo(block.photos.size(), -1);
  for (size_t i = 0; i < block.photos.size(); ++i) {
    const models::Photo& photo = block.photos[i];
    if (!photo.eo) continue;
    ColmapImage image;
    image.id = static_cast<std::uint32_t>(model.images.size() + 1);
    std::tie(image.rotation_camera_from_world, image.translation) = colmap_from_eo(*photo.eo);
    image.camera_id =
        static_cast<std::uint32_t>(block.mounts[static_cast<size_t>(photo.mount)].camera + 1);
    image.name = photo.id + options.image_extension;
    image_of_photo[i] = static_cast<int>(model.images.size());
    model.images.push_back(std::move(image));
  }
  for (const models::ImageObservation& observation : block.images) {
    const int image = image_of_photo[static_cast<size_t>(observation.photo)];
    const std::int64_t point = point_ids[static_cast<size_t>(observation.point)];
    if (image < 0 || point == 0) continue;
    ColmapImage& out = model.images[static_cast<size_t>(image)];
    const ColmapPixelFrame& frame = frames[out.camera_id - 1];
    model.points[static_cast<size_t>(point - 1)].track.push_back(
        {out.id, static_cast<std::uint32_t>(out.points2d.size())});
    out.points2d.push_back({frame.pixel(observation.xy_m), point});
  }
}

// ERROR of every point: the mean over its track of |projected - measured|, pixels.
void set_reprojection_errors(ColmapModel& model) {
  for (ColmapPoint3D& point : model.points) {
    double sum = 0;
    for (const ColmapTrackElement& element : point.track) {
      const ColmapImage& image = model.images[element.image_id - 1];
      const ColmapCamera& camera = model.cameras[image.camera_id - 1];
      const auto projected = colmap_project(camera, image, point.xyz);
      const Eigen::Vector2d& measured = image.points2d[element.point2d_index].xy_px;
      sum += projected ? (*projected - measured).norm() : 0;
    }
    point.error_px = point.track.empty() ? 0 : sum / static_cast<double>(point.track.size());
  }
}

}  // namespace

ColmapExport export_colmap(const models::Block& block, const ColmapExportOptions& options) {
  ColmapExport out;
  const std::vector<ColmapPixelFrame> frames = add_cameras(block, options, out);
  const std::vector<std::int64_t> point_ids = add_points(block, out.model);
  add_images(block, frames, point_ids, options, out.model);
  set_reprojection_errors(out.model);
  return out;
}

std::optional<Eigen::Vector2d> colmap_project(const ColmapCamera& camera, const ColmapImage& image,
                                              const Eigen::Vector3d& world) {
  const Eigen::Vector3d p = image.rotation_camera_from_world * world + image.translation;
  if (p.z() <= 0) return std::nullopt;
  const std::vector<double>& k = camera.params;
  const Eigen::Vector2d ideal = p.head<2>() / p.z();
  if (camera.model == "SIMPLE_PINHOLE")
    return Eigen::Vector2d(k[0] * ideal.x() + k[1], k[0] * ideal.y() + k[2]);
  if (camera.model == "OPENCV") {
    const Eigen::Vector2d d = models::colmap_distort({k[4], k[5], k[6], k[7]}, ideal);
    return Eigen::Vector2d(k[0] * d.x() + k[2], k[1] * d.y() + k[3]);
  }
  if (camera.model == "PINHOLE")
    return Eigen::Vector2d(k[0] * ideal.x() + k[2], k[1] * ideal.y() + k[3]);
  const models::ColmapDistortion radial{k[3], camera.model == "RADIAL" ? k[4] : 0, 0, 0};
  const Eigen::Vector2d d = models::colmap_distort(radial, ideal);
  return Eigen::Vector2d(k[0] * d.x() + k[1], k[0] * d.y() + k[2]);
}

}  // namespace alidade::io
