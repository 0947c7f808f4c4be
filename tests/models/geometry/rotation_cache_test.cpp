// The per-thread rotation cache (models/geometry/rotation_cache.cpp) returns exactly
// what rotation_opk_and_derivatives returns: for angles seen before, for
// angles changed in place (a parameter update), and for two photos whose
// blocks share a slot.
#include "alidade/models/geometry/rotation_cache.hpp"

#include <catch2/catch.hpp>

#include <vector>

using namespace alidade::models;

namespace {

bool same(const RotationAndDerivatives& a, const RotationAndDerivatives& b) {
  return a.r == b.r && a.d_r[0] == b.d_r[0] && a.d_r[1] == b.d_r[1] && a.d_r[2] == b.d_r[2];
}

RotationAndDerivatives direct(const double* opk_rad) {
  return rotation_opk_and_derivatives(Eigen::Vector3d(opk_rad[0], opk_rad[1], opk_rad[2]));
}

}  // namespace

TEST_CASE("rotation cache: repeated, updated and colliding angles", "[rotation]") {
  // Photo blocks of 6 values (X0, Y0, Z0, omega, phi, kappa), as in a
  // parameter vector; blocks 0 and 512 are 512 * 48 bytes apart and share a slot.
  std::vector<double> blocks(6 * 513, 0.0);
  double* first = blocks.data() + 3;
  double* colliding = blocks.data() + 6 * 512 + 3;
  first[0] = 0.01, first[1] = -0.02, first[2] = 1.5;
  colliding[0] = -0.03, colliding[1] = 0.04, colliding[2] = -1.2;

  CHECK(same(cached_rotation_opk_and_derivatives(first), direct(first)));
  CHECK(same(cached_rotation_opk_and_derivatives(first), direct(first)));  // a hit

  first[2] += 1e-12;  // updated in place: same address, new angles
  CHECK(same(cached_rotation_opk_and_derivatives(first), direct(first)));

  for (int round = 0; round < 3; ++round) {
    CHECK(same(cached_rotation_opk_and_derivatives(colliding), direct(colliding)));
    CHECK(same(cached_rotation_opk_and_derivatives(first), direct(first)));
  }
}
