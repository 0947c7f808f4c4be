// Tests of models/pipeline/last_state_summary: v / sigma per kind and per
// photo at the last state, rejected observations left out, undefined
// residuals counted apart; values worked out by hand.
#include "alidade/models/pipeline/last_state_summary.hpp"

#include "alidade/models/pipeline/adjustment_result.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace alidade;

namespace {

models::ObservationResult image(const std::string& photo, double vx_m, double vy_m) {
  models::ObservationResult o;
  o.kind = models::ObservationKind::image;
  o.photo = photo;
  o.components = {0, 1};
  o.residual = {vx_m, vy_m};
  o.sigma = {5e-6, 5e-6};
  return o;
}

// A few products and quotients of decimals: 1e-12 relative is ample.
constexpr double kRounding = 1e-12;

}  // namespace

TEST_CASE("last state: v / sigma per kind and photo, the worst photo first") {
  models::AdjustmentResult result;
  result.observations.push_back(image("p1", 5e-6, -5e-6));   // v / sigma 1, -1
  result.observations.push_back(image("p2", 15e-6, 20e-6));  // 3, 4
  result.observations.push_back(image("p2", std::numeric_limits<double>::quiet_NaN(), 0));
  models::ObservationResult rejected = image("p1", 1.0, 1.0);
  rejected.rejected = true;
  result.observations.push_back(rejected);
  const models::LastStateSummary s = models::summarise_last_state(result);
  REQUIRE(s.kinds.size() == 1);
  CHECK(s.kinds[0].kind == "image");
  CHECK(s.kinds[0].normalised.count == 5);
  CHECK(s.kinds[0].normalised.skipped == 1);  // the undefined x of p2
  CHECK(s.kinds[0].normalised.largest_abs == Approx(4).epsilon(kRounding));
  CHECK(s.kinds[0].normalised.rms == Approx(std::sqrt(27.0 / 5)).epsilon(kRounding));
  REQUIRE(s.photos.size() == 2);
  CHECK(s.photos[0].photo == "p2");  // RMS v/sigma sqrt(25 / 3) against 1
  CHECK(s.photos[0].rays == 2);
  CHECK(s.photos[0].x.count == 1);
  CHECK(s.photos[0].y.rms == Approx(std::sqrt(400e-12 / 2)).epsilon(kRounding));
  CHECK(s.photos[1].photo == "p1");
  CHECK(s.photos[1].rays == 1);  // the rejected ray left out
  CHECK(s.photos[1].normalised.rms == Approx(1).epsilon(kRounding));
}
