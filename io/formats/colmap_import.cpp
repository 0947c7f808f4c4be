// A COLMAP sparse model as an alidade block (colmap_import.hpp).
#include "alidade/io/formats/colmap_import.hpp"

#include "alidade/models/input_error.hpp"

#include <fmt/core.h>

#include <filesystem>
#include <set>
#include <unordered_map>
#include <utility>

namespace alidade::io {
namespace {

using models::InputError;
using models::SourceLocation;

SourceLocation in_file(const std::string& file) {
  return {file, 0};
}

// Cameras and mounts; returns the index of each CAMERA_ID.
std::unordered_map<std::uint32_t, int> add_cameras(const ColmapModel& model, double pixel_m,
                                                   ColmapImport& out) {
  std::unordered_map<std::uint32_t, int> index;
  for (const ColmapCamera& camera : model.cameras) {
    const SourceLocation where = in_file(model.cameras_file);
    if (!index.emplace(camera.id, static_cast<int>(index.size())).second)
      throw InputError(where, fmt::format("camera {} is given twice", camera.id));
    ConvertedCamera converted = camera_from_colmap(camera, pixel_m, where);
    converted.camera.where = where;
    out.block.cameras.push_back(converted.camera);
    models::Mount mount;
    mount.id = converted.camera.id;
    mount.camera = index.at(camera.id);
    mount.where = where;
    out.block.mounts.push_back(mount);
    out.report.cameras.push_back(std::move(converted));
  }
  return index;
}

// Points; returns the index of each POINT3D_ID.
std::unordered_map<std::int64_t, int> add_points(const ColmapModel& model, models::Block& block) {
  std::unordered_map<std::int64_t, int> index;
  for (const ColmapPoint3D& point : model.points) {
    if (!index.emplace(point.id, static_cast<int>(block.points.size())).second)
      throw InputError(in_file(model.points_file),
                       fmt::format("point3D {} is given twice", point.id));
    models::Point tie;
    tie.id = std::to_string(point.id);
    tie.approx = point.xyz;
    tie.where = in_file(model.points_file);
    block.points.push_back(std::move(tie));
  }
  return index;
}

models::Photo photo_of(const ColmapImage& image, int mount, const std::string& file) {
  models::Photo photo;
  photo.id = photo_name(image.name);
  if (photo.id.empty() || photo.id.find_first_of(" \t") != std::string::npos)
    throw InputError(in_file(file),
                     fmt::format("image {}: its NAME gives no photo name without blanks", image.id),
                     image.name);
  photo.mount = mount;
  photo.eo = eo_from_colmap(image.rotation_camera_from_world, image.translation);
  photo.where = in_file(file);
  return photo;
}

void add_observations(const ColmapImage& image, int photo, const ColmapPixelFrame& frame,
                      const std::unordered_map<std::int64_t, int>& points, const std::string& file,
                      ColmapImport& out) {
  std::set<int> measured;
  for (size_t i = 0; i < image.points2d.size(); ++i) {
    const ColmapPoint2D& point2d = image.points2d[i];
    if (point2d.point3d_id == kNoPoint3D) continue;
    const auto found = points.find(point2d.point3d_id);
    if (found == points.end())
      throw InputError(in_file(file),
                       fmt::format("image {}, points2D {}: point3D {} is not in the points3D file",
                                   image.id, i, point2d.point3d_id));
    if (!measured.insert(found->second).second) {
      ++out.report.repeated_measurements;
      continue;
    }
    models::ImageObservation observation;
    observation.photo = photo;
    observation.point = found->second;
    observation.xy_m = frame.image_m(point2d.xy_px);
    if (frame.pixel_y_m != frame.pixel_x_m)
      observation.sigma_m = {frame.pixel_x_m, frame.pixel_y_m};
    observation.where = in_file(file);
    out.block.images.push_back(observation);
  }
}

}  // namespace

std::string photo_name(const std::string& image_name) {
  return std::filesystem::path(image_name).replace_extension().string();
}

ColmapImport import_colmap(const ColmapModel& model, double pixel_m) {
  ColmapImport out;
  out.block.title =
      "COLMAP model " + std::filesystem::path(model.cameras_file).parent_path().string();
  const auto cameras = add_cameras(model, pixel_m, out);
  const auto points = add_points(model, out.block);
  std::set<std::string> names;
  std::set<std::uint32_t> ids;
  for (const ColmapImage& image : model.images) {
    const auto camera = cameras.find(image.camera_id);
    if (camera == cameras.end())
      throw InputError(
          in_file(model.images_file),
          fmt::format("image {}: camera {} is not in the cameras file", image.id, image.camera_id));
    if (!ids.insert(image.id).second)
      throw InputError(in_file(model.images_file),
                       fmt::format("image {} is given twice", image.id));
    models::Photo photo = photo_of(image, camera->second, model.images_file);
    if (!names.insert(photo.id).second)
      throw InputError(
          in_file(model.images_file),
          fmt::format("image {}: photo name {} is that of another image", image.id, photo.id),
          image.name);
    out.block.photos.push_back(std::move(photo));
    add_observations(image, static_cast<int>(out.block.photos.size()) - 1,
                     out.report.cameras[static_cast<size_t>(camera->second)].frame, points,
                     model.images_file, out);
  }
  out.block.sigmas.image_m = Eigen::Vector2d::Constant(pixel_m);
  return out;
}

}  // namespace alidade::io
