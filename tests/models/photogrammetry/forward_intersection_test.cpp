// Forward intersection of one point (models/photogrammetry/forward_intersection)
// on the hand-built blocks of synthetic_block.hpp, from the true orientations
// and error-free image points.
#include "alidade/models/photogrammetry/forward_intersection.hpp"

#include "models/synthetic_block.hpp"

#include <catch2/catch.hpp>

#include <optional>
#include <string>
#include <vector>

using namespace alidade;
using namespace alidade::testing;
using models::FrameKind;

namespace {

std::vector<int> images_of_point(const SyntheticBlock& s, int q) {
  std::vector<int> images;
  for (int i = 0; i < static_cast<int>(s.block.images.size()); ++i)
    if (s.block.images[i].point == q) images.push_back(i);
  return images;
}

std::vector<std::optional<models::ExteriorOrientation>> true_orientations(const SyntheticBlock& s) {
  return {s.true_eo.begin(), s.true_eo.end()};
}

}  // namespace

TEST_CASE("forward intersection: error-free images from the true orientations give the true point",
          "[intersection]") {
  const FrameKind kind = GENERATE(FrameKind::local, FrameKind::utm, FrameKind::geocentric);
  INFO("frame " << frame_name(kind));
  BlockSpec spec;
  spec.frame = kind;
  spec.strips = 2;
  const SyntheticBlock s = make_block(spec);
  const models::BlockCollinearity collinearity(s.block);
  const auto eo = true_orientations(s);
  double worst_m = 0;
  for (int q = 0; q < static_cast<int>(s.block.points.size()); ++q) {
    const std::vector<int> images = images_of_point(s, q);
    const models::Intersection x = models::intersect_point(collinearity, images, eo);
    INFO("point " << q << ": " << x.failure);
    REQUIRE(x.point_m);
    CHECK(x.rays == static_cast<int>(images.size()));
    worst_m = std::max(worst_m, (*x.point_m - s.true_point_m[q]).cwiseAbs().maxCoeff());
  }
  // Rounding only: geocentric coordinates of 6.4e6 m carry 1e-9 m, the image
  // points are exact to rounding; 1e-7 m leaves a factor 100 for the geometry.
  INFO("largest error " << worst_m << " m");
  CHECK(worst_m < 1e-7);
}

TEST_CASE("forward intersection: one oriented photo is too few", "[intersection]") {
  const SyntheticBlock s = make_block({});
  const models::BlockCollinearity collinearity(s.block);
  auto eo = true_orientations(s);
  int q = 0;
  while (images_of_point(s, q).size() < 2) ++q;
  const std::vector<int> images = images_of_point(s, q);
  for (size_t k = 1; k < images.size(); ++k) eo[s.block.images[images[k]].photo].reset();
  const models::Intersection x = models::intersect_point(collinearity, images, eo);
  CHECK_FALSE(x.point_m);
  CHECK(x.rays == 1);
  CHECK_THAT(x.failure, Catch::Contains("forward intersection needs at least 2"));
}

TEST_CASE("forward intersection: parallel rays are refused", "[intersection]") {
  // Photo 1 moved to 5 m beside photo 0, with photo 0's attitude and image
  // point: the two rays are parallel, below kMinIntersectionAngle_rad.
  SyntheticBlock s = make_block({});
  auto eo = true_orientations(s);
  auto image_in = [&](int point, int photo) {
    for (int i : images_of_point(s, point))
      if (s.block.images[i].photo == photo) return i;
    return -1;
  };
  int q = 0;
  while (image_in(q, 0) < 0 || image_in(q, 1) < 0) ++q;
  const std::vector<int> images = {image_in(q, 0), image_in(q, 1)};
  models::ExteriorOrientation moved = s.true_eo[0];
  moved[0] += 5;
  eo[1] = moved;
  s.block.images[images[1]].xy_m = s.block.images[images[0]].xy_m;
  const models::BlockCollinearity collinearity(s.block);
  const models::Intersection x = models::intersect_point(collinearity, images, eo);
  CHECK_FALSE(x.point_m);
  CHECK(x.rays == 2);
  CHECK_THAT(x.failure, Catch::Contains("nearly parallel"));
}
