// Tests of the statistics a direct georeferencing's result holds for its
// report (models/pipeline/georeference_block.hpp): the oriented photos with
// the mean and largest of their sigmas, and the check-point statistics with
// a height not given left out of H only; on the hand-built block of
// synthetic_block.hpp, the expected values summed here from the result's own
// parameters and differences.
#include "alidade/models/pipeline/georeference_block.hpp"

#include "models/synthetic_block.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

using namespace alidade;
using namespace alidade::testing;

namespace {

// Sums of a few dozen sigmas or squares in another order: 1e-12 relative.
constexpr double kRounding = 1e-12;

}  // namespace

TEST_CASE("georeference: the oriented photos with the mean and largest of their sigmas") {
  SyntheticBlock s = make_block({});
  remove_gps_imu(s.block, 1);  // photo 1 is not oriented
  const models::AdjustmentResult result = models::georeference_block(s.block, "p");
  const models::OrientationPrecision& precision = result.orientation_precision;
  CHECK(precision.photos == static_cast<int>(s.block.photos.size()) - 1);
  const std::array<std::string, 6> components{".X", ".Y", ".Z", ".omega", ".phi", ".kappa"};
  for (std::size_t c = 0; c < components.size(); ++c) {
    double sum = 0, largest = 0;
    int count = 0;
    for (const models::ParameterResult& p : result.parameters)
      if (p.name.starts_with("photo.") && p.name.ends_with(components[c]))
        sum += p.sigma, largest = std::max(largest, p.sigma), ++count;
    INFO("component " << components[c]);
    CHECK(count == precision.photos);
    CHECK(precision.sigma[c].mean == Approx(sum / count).epsilon(kRounding));
    CHECK(precision.sigma[c].largest_abs == largest);
    CHECK(largest > 0);
  }
}

TEST_CASE("georeference: check-point statistics leave a height not given out of H only") {
  // Check points given off their truth by known offsets d_k = (0.01 (k + 1), -0.02,
  // 0.03 (k mod 3)) m: given - intersected is d_k up to the intersection's rounding
  // (below 1e-8 m, direct_georeferencing_test), so 1e-7 m bounds every statistic's error.
  constexpr double kIntersection_m = 1e-7;
  SyntheticBlock s = make_block({});
  std::array<double, 3> squares{};
  std::array<int, 3> count{};
  int k = 0;
  for (int q = 0; q < static_cast<int>(s.block.points.size()); q += 5, ++k) {
    give_point(s, q, models::PointKind::check);
    const Eigen::Vector3d d(0.01 * (k + 1), -0.02, 0.03 * (k % 3));
    s.block.points[q].given += d;
    for (int a = 0; a < 3; ++a)
      if (a != 2 || k > 0) squares[a] += d(a) * d(a), ++count[a];
  }
  s.block.points[0].observed[2] = false;  // the first check point's height not given
  const models::AdjustmentResult result = models::georeference_block(s.block, "p");
  const models::CheckpointStatistics& statistics = result.checkpoint_statistics;
  REQUIRE(k > 3);
  REQUIRE(statistics.intersected == k);  // every check point is seen by two photos or more
  CHECK(statistics.difference[0].count == k);
  CHECK(statistics.difference[2].count == k - 1);
  CHECK(statistics.predicted_sigma[2].count == k - 1);
  for (int a = 0; a < 3; ++a) {
    INFO("axis " << a);
    CHECK(statistics.difference[a].rms ==
          Approx(std::sqrt(squares[a] / count[a])).margin(kIntersection_m));
    CHECK(statistics.predicted_sigma[a].rms > 0);
    CHECK(statistics.observed_over_predicted[a] ==
          Approx(statistics.difference[a].rms / statistics.predicted_sigma[a].rms)
              .epsilon(kRounding));
  }
  CHECK(statistics.difference[1].mean == Approx(-0.02).margin(kIntersection_m));
  CHECK(statistics.difference[0].largest_abs == Approx(0.01 * k).margin(kIntersection_m));
}
