// Space resection of one photo (models/photogrammetry/space_resection) on the
// hand-built blocks of synthetic_block.hpp, whose error-free image points
// come from the true orientations.
#include "alidade/models/photogrammetry/space_resection.hpp"

#include "models/synthetic_block.hpp"

#include <catch2/catch.hpp>

#include <optional>
#include <string>
#include <vector>

using namespace alidade;
using namespace alidade::testing;
using models::FrameKind;

namespace {

// The image observations of photo p, and every point's true coordinates as known ones.
struct ResectionInput {
  std::vector<int> images;
  std::vector<std::optional<Eigen::Vector3d>> point_m;
};

ResectionInput input_of(const SyntheticBlock& s, int p) {
  ResectionInput in;
  for (int i = 0; i < static_cast<int>(s.block.images.size()); ++i)
    if (s.block.images[i].photo == p) in.images.push_back(i);
  in.point_m.assign(s.true_point_m.begin(), s.true_point_m.end());
  return in;
}

}  // namespace

TEST_CASE("space resection: error-free images of known points give the true orientation",
          "[resection]") {
  const FrameKind kind = GENERATE(FrameKind::local, FrameKind::utm, FrameKind::geocentric);
  INFO("frame " << frame_name(kind));
  BlockSpec spec;
  spec.frame = kind;
  spec.strips = 2;       // kappa 0 and pi
  spec.tilt_rad = 0.03;  // 1.7 deg: the level start is not the solution
  const SyntheticBlock s = make_block(spec);
  const models::BlockCollinearity collinearity(s.block);
  for (int p = 0; p < static_cast<int>(s.block.photos.size()); ++p) {
    const ResectionInput in = input_of(s, p);
    const models::Resection r = models::resect_photo(collinearity, in.images, in.point_m);
    INFO("photo " << p << ": " << r.failure);
    REQUIRE(r.eo);
    CHECK(r.points == static_cast<int>(in.images.size()));
    // The adjustment stops at the rounding floor of error-free data: what is
    // left is rounding of the projection (geocentric coordinates of 6.4e6 m
    // carry 1e-9 m) amplified by the geometry, far below 1 um and 1e-9 rad.
    const EoError e = eo_error(*r.eo, s.true_eo[p]);
    CHECK(e.position_m < 1e-6);
    CHECK(e.angle_rad < 1e-9);
  }
}

TEST_CASE("space resection: known points on one line leave the orientation undetermined",
          "[resection]") {
  const SyntheticBlock s = make_block({});
  const models::BlockCollinearity collinearity(s.block);
  // The points of photo 1 on the level line n = 0: the rotation about that
  // line is not determined by them.
  ResectionInput in = input_of(s, 1);
  std::erase_if(in.images, [&](int i) {
    return std::abs(s.level_point_m[s.block.images[i].point].y()) > 1e-9;
  });
  REQUIRE(in.images.size() >= 3);
  const models::Resection r = models::resect_photo(collinearity, in.images, in.point_m);
  CHECK_FALSE(r.eo);
  CHECK_THAT(r.failure, Catch::Contains("leave the space resection undetermined"));
}

TEST_CASE("space resection: two known points are too few", "[resection]") {
  const SyntheticBlock s = make_block({});
  const models::BlockCollinearity collinearity(s.block);
  ResectionInput in = input_of(s, 0);
  in.images.resize(2);
  const models::Resection r = models::resect_photo(collinearity, in.images, in.point_m);
  CHECK_FALSE(r.eo);
  CHECK(r.points == 2);
  CHECK_THAT(r.failure, Catch::Contains("only 2 of its image points"));
}
