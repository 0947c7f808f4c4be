// Image coordinates against the camera (see plausibility.hpp). With the
// principal point at the centre, the corner of a frame camera's format lies
// at r = half diagonal from it: 1.06 c for a wide-angle camera (c = 153 mm,
// 230 mm format), 1.85 c for a super-wide-angle one (c = 88 mm). A
// coordinate farther than 2.5 c from the principal point is outside every
// format: pixels (or um) given where the image unit is mm, or image
// coordinates of another camera. The first such record is reported with the
// number of records like it.
#include "alidade/models/checks/plausibility.hpp"

#include <cstdio>
#include <string>

namespace alidade::models {
namespace {

constexpr double kLargestRadiusOverC = 2.5;

bool outside_format(const Block& block, const ImageObservation& image) {
  const Photo& photo = block.photos[static_cast<std::size_t>(image.photo)];
  const Mount& mount = block.mounts[static_cast<std::size_t>(photo.mount)];
  const Camera& camera = block.cameras[static_cast<std::size_t>(mount.camera)];
  const Eigen::Vector2d from_principal_point = image.xy_m - Eigen::Vector2d(camera.x0, camera.y0);
  return from_principal_point.norm() > kLargestRadiusOverC * camera.c;
}

std::string describe(const Block& block, const ImageObservation& image, std::size_t count) {
  const Photo& photo = block.photos[static_cast<std::size_t>(image.photo)];
  const Camera& camera = block.cameras[static_cast<std::size_t>(
      block.mounts[static_cast<std::size_t>(photo.mount)].camera)];
  char text[512];
  std::snprintf(text, sizeof text,
                "image coordinates x, y = %.6g, %.6g mm of point %s in photo %s lie %.1f times "
                "the principal distance (c = %.6g mm) from the principal point, outside any "
                "camera format (%zu image records like it): pixels or um given where the image "
                "unit is mm (units image=)?",
                image.xy_m.x() * 1e3, image.xy_m.y() * 1e3,
                block.points[static_cast<std::size_t>(image.point)].id.c_str(), photo.id.c_str(),
                image.xy_m.norm() / camera.c, camera.c * 1e3, count);
  return text;
}

}  // namespace

void check_image_coordinates(const Block& block) {
  const ImageObservation* first = nullptr;
  std::size_t count = 0;
  for (const ImageObservation& image : block.images) {
    if (image.photo < 0 || image.point < 0 || !outside_format(block, image)) continue;
    if (!first) first = &image;
    ++count;
  }
  if (first) throw InputError(first->where, describe(block, *first, count));
}

}  // namespace alidade::models
