// `fix` and `estimate` of photos and points in the problem builder
// (models/photo_point_requests.hpp) and the preconditions of `datum free`
// (models/free_network.hpp): the components take the requested states and
// given values, and contradictions are InputErrors naming the record's
// file:line and the parameter.
#include "alidade/models/problem_builder.hpp"
#include "system/close_range_block.hpp"

#include <catch2/catch.hpp>

using namespace alidade;
using namespace alidade::models;

namespace {

const SourceLocation kFixLine{"block.adj", 12};
const SourceLocation kEstimateLine{"block.adj", 10};

std::string build_error(const Block& block) {
  try {
    build_problem(block);
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

}  // namespace

TEST_CASE("datum requests: fix holds and estimate weights photos and points at their given values",
          "[system][datum]") {
  Block block = testing::close_range_block(false);
  block.fixes = {{"photo.P0", kFixLine}, {"photo.P4.X", kFixLine}, {"point.p3.Z", kFixLine}};
  block.estimates.push_back({"point.p5.Y", 0.01, kEstimateLine});
  block.estimates.push_back({"photo.P1.kappa", 1e-4, kEstimateLine});
  const BlockProblem built = build_problem(block);
  const lsq::Problem& problem = built.problem;
  using lsq::ComponentState;
  for (int c = 0; c < 6; ++c) CHECK(problem.state(built.photo[0], c) == ComponentState::fixed);
  CHECK(problem.state(built.photo[4], 0) == ComponentState::fixed);
  CHECK(problem.state(built.photo[4], 1) == ComponentState::free);
  CHECK(problem.state(built.point[3], 2) == ComponentState::fixed);
  CHECK(problem.values(built.point[3])[2] == block.points[3].approx->z());
  CHECK(problem.state(built.point[5], 1) == ComponentState::weighted);
  CHECK(problem.prior_value(built.point[5], 1) == block.points[5].approx->y());
  CHECK(problem.prior_sigma(built.point[5], 1) == 0.01);
  CHECK(problem.state(built.photo[1], 5) == ComponentState::weighted);
  CHECK(problem.prior_value(built.photo[1], 5) == (*block.photos[1].eo)[5]);
}

TEST_CASE("datum requests: contradictions and unknown names name the record", "[system][datum]") {
  const Block base = testing::close_range_block(false);
  Block unknown = base;
  unknown.fixes = {{"photo.P99", kFixLine}};
  CHECK_THAT(build_error(unknown),
             Catch::Contains("block.adj:12:") && Catch::Contains("photo.P99"));
  Block component = base;
  component.fixes = {{"point.p1.W", kFixLine}};
  CHECK_THAT(build_error(component), Catch::Contains("unknown component"));
  Block both = base;
  both.estimates.push_back({"photo.P1", 0.01, kEstimateLine});
  both.fixes = {{"photo.P1.Z", kFixLine}};
  CHECK_THAT(build_error(both), Catch::Contains("block.adj:12:") &&
                                    Catch::Contains("estimated at block.adj:10") &&
                                    Catch::Contains("photo.P1.Z"));
  Block twice = base;
  twice.fixes = {{"photo.P1", kFixLine}, {"photo.P1.X", {"block.adj", 13}}};
  CHECK_THAT(build_error(twice), Catch::Contains("block.adj:13:") && Catch::Contains("twice"));
}

TEST_CASE("datum requests: datum free refuses what defines a datum", "[system][datum]") {
  Block base = testing::close_range_block(false);
  base.free_network = {true, {}, {"block.adj", 20}};
  Block with_fix = base;
  with_fix.fixes = {{"photo.P1", kFixLine}};
  CHECK_THAT(build_error(with_fix), Catch::Contains("block.adj:12:"));
  Block with_control = base;
  with_control.points[0].kind = PointKind::control;
  with_control.points[0].given = *with_control.points[0].approx;
  with_control.points[0].observed = {true, true, true};
  CHECK_THAT(build_error(with_control),
             Catch::Contains("block.adj:20:") && Catch::Contains("control"));
  Block unknown_point = base;
  unknown_point.free_network.points = {"p1", "q9"};
  CHECK_THAT(build_error(unknown_point), Catch::Contains("q9"));
  Block two_points = base;
  two_points.free_network.points = {"p1", "p2"};
  CHECK_THAT(build_error(two_points),
             Catch::Contains("block.adj:20:") && Catch::Contains("at least 3 points"));
  Block utm = base;
  utm.frame.kind = FrameKind::utm;
  CHECK_THAT(build_error(utm), Catch::Contains("frame local"));
  CHECK(build_error(base).empty());
}
