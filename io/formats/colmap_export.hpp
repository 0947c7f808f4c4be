// An alidade block as a COLMAP sparse model (docs/colmap.md), for dense
// matching after the adjustment.
//
// The block holds the values to export: each photo's `eo` and each point's
// approximation (the exporter sets them from result.json). Written:
//   - one COLMAP camera per alidade camera (Brown only; an Ebner camera is
//     an error at its record): SIMPLE_PINHOLE without distortion, otherwise
//     OPENCV fitted to the Brown correction (colmap_conversion.hpp), square
//     pixels of `pixel_m`, `image_size_px` when given, otherwise the
//     smallest even W x H centred on the image coordinates' origin that holds
//     every image observation of the camera;
//   - one image per photo with an orientation, NAME the photo ID followed by
//     `image_extension`, its image observations as points2D (the measured
//     pixels);
//   - one point3D per tie or control point with coordinates and observations,
//     its track, colour 128 128 128 and ERROR its mean reprojection error in
//     pixels, computed through the exported COLMAP camera.
// Cameras, images and points are numbered 1, 2, ... in block order.
#pragma once

#include "alidade/io/formats/colmap_conversion.hpp"
#include "alidade/io/formats/colmap_model.hpp"
#include "alidade/models/block.hpp"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace alidade::io {

struct ColmapExportOptions {
  double pixel_m = 1e-6;
  std::optional<std::pair<std::uint64_t, std::uint64_t>> image_size_px;  // W, H
  std::string image_extension;  // appended to the photo ID, e.g. ".jpg"
};

struct ColmapExport {
  ColmapModel model;
  std::vector<ExportedCamera> cameras;  // per Block::cameras (fit_px of each)
};

ColmapExport export_colmap(const models::Block& block, const ColmapExportOptions& options);

// COLMAP's pixel of a world point in an image of `camera` (its projection
// model, colmap_model.hpp), or nullopt behind the camera.
std::optional<Eigen::Vector2d> colmap_project(const ColmapCamera& camera, const ColmapImage& image,
                                              const Eigen::Vector3d& world);

}  // namespace alidade::io
