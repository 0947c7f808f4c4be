// A COLMAP sparse model as an alidade block (docs/colmap.md).
//
// One camera and one mount per COLMAP camera (both named by its CAMERA_ID),
// one photo per image (named by its NAME without the extension, its pose as
// `eo`), one tie point per point3D (named by its POINT3D_ID, its coordinates
// as the approximation) and one image observation per points2D entry that
// names a point3D, converted to image coordinates (colmap_conversion.hpp).
// The frame is `local` at latitude 0, longitude 0 (COLMAP's coordinates are
// arbitrary); the image group's sigma is one pixel (s_x, s_y). Cameras, mounts
// and photos hold nothing else: GPS, IMU, control or a trajectory come from
// the files the user includes.
//
// Errors (models::InputError naming the model file and the record): an image
// whose camera is missing or whose name gives no photo name (empty, blanks,
// or the same as another image's), a points2D entry naming a point3D that
// points3D does not hold, two cameras, images or points with one id.
// A point measured twice in one image keeps its first measurement (counted).
#pragma once

#include "alidade/io/formats/colmap_conversion.hpp"
#include "alidade/io/formats/colmap_model.hpp"
#include "alidade/models/block.hpp"

#include <string>
#include <vector>

namespace alidade::io {

struct ColmapImportReport {
  std::vector<ConvertedCamera> cameras;  // per Block::cameras
  int repeated_measurements = 0;         // second measurements of a point in one image, dropped
};

struct ColmapImport {
  models::Block block;
  ColmapImportReport report;
};

ColmapImport import_colmap(const ColmapModel& model, double pixel_m);

// The photo name of an image name: without its extension ("dir/IMG_1.jpg" ->
// "dir/IMG_1").
std::string photo_name(const std::string& image_name);

}  // namespace alidade::io
