// Records that parse and can be adjusted but are suspect (see
// plausibility.hpp); each is a warning naming the record's file:line:
//   photo_without_images:  a photo with GPS or IMU observations but no image
//                          point: it is oriented from GPS/IMU alone and checks nothing;
//   point_not_measured:    a point no image observation names (an ID typed
//                          differently in the image records?);
//   overlapping_estimates: two estimate requests for the same parameter, or
//                          one naming a group and one a component of it (the
//                          later one decides; was another parameter meant?);
//   control_fixed:         a control point with sigma 0 in every given
//                          coordinate: held fixed, it gets no residual and no
//                          test (sigma 0 taken for "the default"?).
#include "alidade/models/checks/plausibility.hpp"

#include <string>
#include <vector>

namespace alidade::models {
namespace {

void warn_photos_without_images(const Block& block, Warnings& warnings) {
  std::vector<int> images(block.photos.size(), 0), sensors(block.photos.size(), 0);
  for (const ImageObservation& image : block.images)
    ++images[static_cast<std::size_t>(image.photo)];
  for (const GpsObservation& gps : block.gps) ++sensors[static_cast<std::size_t>(gps.photo)];
  for (const ImuObservation& imu : block.imu) ++sensors[static_cast<std::size_t>(imu.photo)];
  for (std::size_t p = 0; p < block.photos.size(); ++p)
    if (sensors[p] > 0 && images[p] == 0)
      warnings.push_back({"photo_without_images",
                          location_prefix(block.photos[p].where) + "photo " + block.photos[p].id +
                              " has GPS/IMU observations but no image points: it is oriented "
                              "from GPS/IMU alone and checks nothing (its image file not "
                              "included, or its ID spelt differently there?)"});
}

void warn_points_not_measured(const Block& block, Warnings& warnings) {
  std::vector<int> rays(block.points.size(), 0);
  for (const ImageObservation& image : block.images) ++rays[static_cast<std::size_t>(image.point)];
  for (std::size_t q = 0; q < block.points.size(); ++q)
    if (rays[q] == 0)
      warnings.push_back({"point_not_measured",
                          location_prefix(block.points[q].where) + "point " + block.points[q].id +
                              " is measured in no photo: it takes no part in the adjustment "
                              "(its ID spelt differently in the image records?)"});
}

// Whether `a` and `b` name the same parameter or one a component of the other.
bool overlap(const std::string& a, const std::string& b) {
  const std::string& shorter = a.size() <= b.size() ? a : b;
  const std::string& longer = a.size() <= b.size() ? b : a;
  return longer.compare(0, shorter.size(), shorter) == 0 &&
         (longer.size() == shorter.size() || longer[shorter.size()] == '.');
}

void warn_overlapping_estimates(const Block& block, Warnings& warnings) {
  const std::vector<EstimateRequest>& requests = block.estimates;
  for (std::size_t i = 0; i < requests.size(); ++i)
    for (std::size_t j = i + 1; j < requests.size(); ++j)
      if (overlap(requests[i].name, requests[j].name))
        warnings.push_back(
            {"overlapping_estimates",
             location_prefix(requests[j].where) + "estimate " + requests[j].name +
                 " overlaps estimate " + requests[i].name + " of " +
                 location_prefix(requests[i].where) +
                 "the later request decides for the components both name (another parameter "
                 "meant?)"});
}

bool fixed_everywhere(const Point& point) {
  if (point.kind != PointKind::control || point.covariance_m2) return false;
  for (int k = 0; k < 3; ++k)
    if (point.observed[static_cast<std::size_t>(k)] && point.sigma_m[k] != 0) return false;
  return true;
}

void warn_fixed_control(const Block& block, Warnings& warnings) {
  for (const Point& point : block.points)
    if (fixed_everywhere(point))
      warnings.push_back(
          {"control_fixed", location_prefix(point.where) + "control " + point.id +
                                " has sigma 0 in every coordinate: it is held fixed and gets no "
                                "residual and no test (sigma 0 meant as the default? leave sigma= "
                                "out for the sigma record's value)"});
}

}  // namespace

Warnings find_suspect_records(const Block& block) {
  Warnings warnings;
  warn_photos_without_images(block, warnings);
  warn_points_not_measured(block, warnings);
  warn_overlapping_estimates(block, warnings);
  warn_fixed_control(block, warnings);
  return warnings;
}

Warnings check_plausibility(const Block& block) {
  check_camera_constants(block);
  check_image_coordinates(block);
  check_frame_coordinates(block);
  check_imu_heading_units(block);
  return find_suspect_records(block);
}

}  // namespace alidade::models
