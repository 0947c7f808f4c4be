// Tests of models/geometry/colmap_distortion: the inversion of COLMAP's
// distortion, the first-order agreement of the Brown fit with COLMAP's
// coefficients (to first order in k the inverse of u (1 + k r2) is
// u (1 - k r2), and Brown evaluated at the measured point is d(m) = m k r2,
// so Brown's k1 must equal COLMAP's k1 to O(k^2)), and the two fits
// inverting each other.
#include "alidade/models/geometry/colmap_distortion.hpp"

#include <catch2/catch.hpp>

namespace {

using namespace alidade::models;

// The measured points of a 3:2 format at normalised radius up to 0.75.
std::vector<Eigen::Vector2d> format_grid() {
  return rectangle_grid(-0.625, 0.625, -0.42, 0.42, 21);
}

}  // namespace

TEST_CASE("colmap distortion: undistortion inverts the distortion", "[colmap]") {
  const ColmapDistortion lens{-0.05, 0.01, 4e-4, -3e-4};
  for (const Eigen::Vector2d& ideal : format_grid()) {
    const auto back = colmap_undistort(lens, colmap_distort(lens, ideal));
    REQUIRE(back);
    CHECK((*back - ideal).norm() < 1e-13);  // the iteration stops at 1e-14
  }
  // A distortion whose fixed-point iteration diverges: no ideal point.
  CHECK_FALSE(colmap_undistort({-3.0, 0, 0, 0}, {0.6, 0.4}));
}

TEST_CASE("colmap distortion: Brown's k1 is COLMAP's to first order", "[colmap]") {
  for (double k : {-1e-3, 1e-3}) {
    const auto fitted = brown_from_colmap({k, 0, 0, 0}, format_grid(), false);
    REQUIRE(fitted);
    // The second-order terms are of size k^2 (a few k^2 with r2 <= 0.56).
    CHECK(fitted->brown.k1 == Approx(k).margin(5 * k * k));
    CHECK(fitted->brown.p1 == 0);
    CHECK(fitted->fit.largest < 1e-9);  // k1 k2 k3 absorb the O(k^2) series almost exactly
  }
}

TEST_CASE("colmap distortion: the fits in the two directions invert each other", "[colmap]") {
  const ColmapDistortion lens{-0.02, 0.005, 2e-4, -1e-4};
  const auto brown = brown_from_colmap(lens, format_grid(), true);
  REQUIRE(brown);
  const ColmapFromBrown back = colmap_from_brown(brown->brown, format_grid());
  // Both misfits are below 1e-5 of the focal length for this lens, so the
  // coefficients come back to that order.
  CHECK(brown->fit.largest < 1e-5);
  CHECK(back.fit.largest < 2e-5);
  CHECK(back.distortion.k1 == Approx(lens.k1).margin(1e-4));
  CHECK(back.distortion.k2 == Approx(lens.k2).margin(1e-3));
  CHECK(back.distortion.p1 == Approx(lens.p1).margin(1e-5));
  CHECK(back.distortion.p2 == Approx(lens.p2).margin(1e-5));
}
