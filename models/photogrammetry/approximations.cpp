// Approximations for every photo and point (see approximations.hpp).
#include "alidade/models/photogrammetry/approximations.hpp"

#include "alidade/models/photogrammetry/collinearity.hpp"
#include "alidade/models/photogrammetry/forward_intersection.hpp"
#include "alidade/models/photogrammetry/gps_imu_orientation.hpp"
#include "alidade/models/photogrammetry/space_resection.hpp"

#include <optional>
#include <string>
#include <vector>

namespace alidade::models {

namespace {

using models::Block;
using models::InputError;
using models::Point;
using models::PointKind;

bool fully_given(const Point& point) {
  return point.kind == PointKind::control && point.observed[0] && point.observed[1] &&
         point.observed[2];
}

// Tie points with image observations and partially given control points,
// when they have no approximation.
bool needs_approximation(const Point& point, int image_count) {
  if (point.approx) return false;
  if (point.kind == PointKind::tie) return image_count > 0;
  return point.kind == PointKind::control && !fully_given(point);
}

class Approximator {
 public:
  explicit Approximator(Block& block)
      : block_(block),
        collinearity_(block),
        images_of_photo_(block.photos.size()),
        images_of_point_(block.points.size()),
        eo_(block.photos.size()),
        point_m_(block.points.size()),
        photo_failure_(block.photos.size()),
        point_failure_(block.points.size()) {
    for (int i = 0; i < static_cast<int>(block.images.size()); ++i) {
      const auto& image = block.images[i];
      if (block.points[image.point].kind == PointKind::check) continue;
      images_of_photo_[image.photo].push_back(i);
      images_of_point_[image.point].push_back(i);
    }
  }

  void run() {
    orient_directly();
    take_known_points();
    for (;;) {
      const int intersected = intersect_pending();
      const int resected = resect_pending();
      if (intersected + resected == 0) break;
    }
    report_photo_failures();
    if (resected_any_) reintersect();
    report_point_failures();
    store();
  }

 private:
  void orient_directly() {
    const auto from_gps_imu = eo_from_gps_imu(block_);
    for (size_t p = 0; p < block_.photos.size(); ++p)
      eo_[p] = block_.photos[p].eo ? block_.photos[p].eo : from_gps_imu[p];
  }

  void take_known_points() {
    for (size_t q = 0; q < block_.points.size(); ++q) {
      const auto& point = block_.points[q];
      if (point.approx)
        point_m_[q] = point.approx;
      else if (fully_given(point))
        point_m_[q] = point.given;
      else if (point.kind == PointKind::control && images_of_point_[q].empty())
        point_failure_[q] =
            "control point has unobserved coordinates and no image points to intersect them from";
      else if (needs_approximation(point, static_cast<int>(images_of_point_[q].size())))
        pending_points_.push_back(static_cast<int>(q));
    }
  }

  int intersect_pending() {
    int done = 0;
    std::vector<int> still;
    for (const int q : pending_points_) {
      const Intersection x = intersect_point(collinearity_, images_of_point_[q], eo_);
      if (x.point_m) {
        point_m_[q] = x.point_m;
        intersected_.push_back(q);
        ++done;
      } else {
        point_failure_[q] = x.failure;
        still.push_back(q);
      }
    }
    pending_points_ = std::move(still);
    return done;
  }

  int resect_pending() {
    int done = 0;
    for (size_t p = 0; p < block_.photos.size(); ++p) {
      if (eo_[p]) continue;
      const Resection r = resect_photo(collinearity_, images_of_photo_[p], point_m_);
      if (r.eo) {
        eo_[p] = r.eo;
        resected_any_ = true;
        ++done;
      } else {
        photo_failure_[p] =
            "has no eo= and no full GPS position with a full IMU attitude, and " + r.failure;
      }
    }
    return done;
  }

  void reintersect() {
    for (const int q : intersected_) {
      const Intersection x = intersect_point(collinearity_, images_of_point_[q], eo_);
      if (x.point_m) point_m_[q] = x.point_m;
    }
  }

  void report_photo_failures() const {
    for (size_t p = 0; p < block_.photos.size(); ++p)
      if (!eo_[p])
        throw InputError(block_.photos[p].where,
                         "cannot approximate the exterior orientation of photo '" +
                             block_.photos[p].id + "': it " + photo_failure_[p]);
  }

  void report_point_failures() const {
    for (size_t q = 0; q < block_.points.size(); ++q)
      if (!point_failure_[q].empty() && !point_m_[q])
        throw InputError(block_.points[q].where, "cannot approximate the coordinates of point '" +
                                                     block_.points[q].id +
                                                     "': " + point_failure_[q]);
  }

  void store() {
    for (size_t p = 0; p < block_.photos.size(); ++p) block_.photos[p].eo = eo_[p];
    for (const int q : intersected_) {
      auto& point = block_.points[q];
      Eigen::Vector3d approx = *point_m_[q];
      for (int c = 0; c < 3; ++c)
        if (point.observed[c]) approx(c) = point.given(c);
      point.approx = approx;
    }
  }

  Block& block_;
  BlockCollinearity collinearity_;
  std::vector<std::vector<int>> images_of_photo_, images_of_point_;  // check points left out
  std::vector<std::optional<ExteriorOrientation>> eo_;
  std::vector<std::optional<Eigen::Vector3d>> point_m_;  // known or intersected
  std::vector<int> pending_points_, intersected_;
  std::vector<std::string> photo_failure_, point_failure_;
  bool resected_any_ = false;
};

}  // namespace

void compute_approximations(Block& block) {
  Approximator(block).run();
}

}  // namespace alidade::models
