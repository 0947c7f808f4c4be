// COLMAP's camera model names, ids and parameter counts (colmap_model.hpp).
#include "alidade/io/formats/colmap_model.hpp"

#include <array>
#include <cmath>

namespace alidade::io {
namespace {

// COLMAP's model ids 0..10 (src/base/camera_models.h), with the parameter
// count of the models alidade converts (0: not converted).
struct ModelEntry {
  std::string_view name;
  int parameters;
};
constexpr std::array<ModelEntry, 11> kModels{{{"SIMPLE_PINHOLE", 3},
                                              {"PINHOLE", 4},
                                              {"SIMPLE_RADIAL", 4},
                                              {"RADIAL", 5},
                                              {"OPENCV", 8},
                                              {"OPENCV_FISHEYE", 0},
                                              {"FULL_OPENCV", 0},
                                              {"FOV", 0},
                                              {"SIMPLE_RADIAL_FISHEYE", 0},
                                              {"RADIAL_FISHEYE", 0},
                                              {"THIN_PRISM_FISHEYE", 0}}};

}  // namespace

int colmap_parameter_count(std::string_view model) {
  for (const ModelEntry& entry : kModels)
    if (entry.name == model) return entry.parameters;
  return 0;
}

std::string colmap_model_name(int model_id) {
  if (model_id < 0 || model_id >= static_cast<int>(kModels.size())) return {};
  return std::string(kModels[static_cast<size_t>(model_id)].name);
}

std::string colmap_camera_problem(const ColmapCamera& camera) {
  const int count = colmap_parameter_count(camera.model);
  if (count == 0)
    return "camera model " + camera.model +
           " is not converted (SIMPLE_PINHOLE, PINHOLE, SIMPLE_RADIAL, RADIAL, OPENCV are)";
  if (static_cast<int>(camera.params.size()) != count)
    return camera.model + " takes " + std::to_string(count) + " parameters, not " +
           std::to_string(camera.params.size());
  if (camera.width == 0 || camera.height == 0) return "the image size must be positive";
  for (double value : camera.params)
    if (!std::isfinite(value)) return "a camera parameter is not finite";
  const bool two_focal = camera.model == "PINHOLE" || camera.model == "OPENCV";
  if (camera.params[0] <= 0 || (two_focal && camera.params[1] <= 0))
    return "the focal length must be positive";
  return {};
}

}  // namespace alidade::io
