// Tests of models/observations/calibration_prior: the residual x - x_cal of
// the carried components, its Jacobian, the components the prior keeps, the
// kind's block-dependent names and units, and the prior in the built problem.
#include "alidade/models/observations/calibration_prior.hpp"

#include "alidade/models/observations/observation_kind.hpp"
#include "alidade/models/problem_builder.hpp"
#include "models/jacobian_check.hpp"

#include <catch2/catch.hpp>

#include <numbers>
#include <set>
#include <string>
#include <vector>

using namespace alidade::models;

namespace {

// Two blocks (a camera's 8 parameters, a lever arm's 3); rows: camera c,
// lever z, camera x0.
CalibrationPriorModel two_block_model() {
  return CalibrationPriorModel({8, 3}, {{0, 0}, {1, 2}, {0, 1}});
}

// A block with one camera and one mount carrying camera c, x0 and the lever
// arm weighted: c 2 um, x0 1 um (correlated 0.5), lever x y z 2 cm; k1 held
// fixed by the calibration (variance 0).
Block carried_block() {
  Block block;
  block.frame.kind = FrameKind::local;
  Camera camera;
  camera.id = "cam";
  camera.c = 0.153;
  block.cameras.push_back(camera);
  Mount mount;
  mount.id = "m1";
  mount.camera = 0;
  mount.lever_m_camera = {0.1, 0.0, 1.2};
  block.mounts.push_back(mount);
  CalibrationCarryOver carried;
  carried.file = "cal/result.json";
  carried.weighted = true;
  carried.names = {"camera.cam.c",     "camera.cam.x0",    "camera.cam.k1",
                   "mount.m1.lever.x", "mount.m1.lever.y", "mount.m1.lever.z"};
  carried.values.resize(6);
  carried.values << 0.153, 0.0, 0.0, 0.1, 0.0, 1.2;
  carried.covariance = Eigen::MatrixXd::Zero(6, 6);
  carried.covariance(0, 0) = 4e-12;
  carried.covariance(1, 1) = 1e-12;
  carried.covariance(0, 1) = carried.covariance(1, 0) = 0.5 * 2e-6 * 1e-6;
  for (int i = 3; i < 6; ++i) carried.covariance(i, i) = 4e-4;
  block.calibration = carried;
  return block;
}

}  // namespace

TEST_CASE("calibration prior: residual is the carried components minus their carried values",
          "[calibration_prior]") {
  const CalibrationPriorModel model = two_block_model();
  CHECK(model.residual_size() == 3);
  CHECK(model.data_size() == 3);
  const std::vector<double> camera{0.15302, 5e-6, -8e-6, 1e-9, 0, 0, 0, 0};
  const std::vector<double> lever{0.075, 0.0, 1.283};
  const std::vector<double> carried{0.15300, 1.283, 4e-6};  // c, lever z, x0
  const double* blocks[2] = {camera.data(), lever.data()};
  double r[3];
  REQUIRE(model.evaluate(carried.data(), blocks, r, nullptr));
  // By hand: 0.15302 - 0.15300 = 2e-5, 1.283 - 1.283 = 0, 5e-6 - 4e-6 = 1e-6;
  // the difference of doubles near 0.153 is exact to 3e-17.
  CHECK(r[0] == Approx(2e-5).margin(1e-16));
  CHECK(r[1] == 0);
  CHECK(r[2] == Approx(1e-6).margin(1e-18));
}

TEST_CASE("calibration prior: Jacobian against central differences", "[calibration_prior]") {
  const CalibrationPriorModel model = two_block_model();
  const std::vector<double> data{0.1530, 1.28, 4e-6};
  const auto comparison = alidade::models::test::compare_jacobians(
      model, data, {{0.15302, 5e-6, -8e-6, 1e-9, 0, 0, 0, 0}, {0.075, 0.0, 1.283}},
      {std::vector<double>(8, 1e-6), std::vector<double>(3, 1e-4)});
  // The model is linear: the central difference is exact up to the rounding
  // of (x + h) - (x - h), about eps |x| / h = 2e-16 * 1.3 / 1e-4 < 1e-11.
  alidade::models::test::check_jacobians(comparison, {1e-9, 1e-11});
}

TEST_CASE("calibration prior: the kept components, names and units", "[calibration_prior]") {
  Block block = carried_block();
  // k1 has no variance: the calibration held it fixed.
  CHECK(calibration_prior_components(block) == std::vector<int>{0, 1, 3, 4, 5});
  block.fixes.push_back({"mount.m1.lever.y", {}});
  CHECK(calibration_prior_components(block) == std::vector<int>{0, 1, 3, 5});
  block.fixes.push_back({"mount.m1", {}});  // a prefix: the whole mount
  CHECK(calibration_prior_components(block) == std::vector<int>{0, 1});
  CHECK(fix_names_parameter("mount.m1.lever", "mount.m1.lever.x"));
  CHECK_FALSE(fix_names_parameter("mount.m1.lev", "mount.m1.lever.x"));
  block.calibration->weighted = false;
  CHECK(calibration_prior_components(block).empty());

  const Block carried = carried_block();
  const ObservationKindInfo& kind = describe(ObservationKind::calibration);
  CHECK(kind.full_size(carried) == 6);
  CHECK(kind.component_name(carried, 1) == "camera.cam.x0");
  CHECK(kind.component_name(carried, 6) == "?");
  CHECK(kind.observed(carried, 0) == std::vector<int>{0, 1, 3, 4, 5});
  CHECK_FALSE(kind.rejectable);
  // Units: each carried parameter's quantity (c an image length, k1 in image
  // units^-2, the lever arm a length), shown in mm, mm^-2 and m by io.
  CHECK(kind.unit_of(carried, 0) == Quantity::image_length);
  CHECK(kind.unit_of(carried, 2) == Quantity::per_image_2);
  CHECK(kind.unit_of(carried, 5) == Quantity::length);
  // The other kinds keep their fixed sets whatever the block.
  CHECK(describe(ObservationKind::gps).full_size(carried) == 3);
  CHECK(describe(ObservationKind::gps).component_name(carried, 2) == "Z");
}

TEST_CASE("calibration prior: one observation over the carried blocks in group calibration",
          "[calibration_prior]") {
  const Block block = carried_block();
  const BlockProblem built = build_problem(block);
  const auto& problem = built.problem;
  REQUIRE(built.calibration_observation >= 0);
  const auto i = built.calibration_observation;
  CHECK(built.source[static_cast<std::size_t>(i)].kind == ObservationKind::calibration);
  CHECK(problem.group_name(problem.observation(i).group) == "calibration");
  std::set<std::string> blocks;
  for (const auto b : problem.observation_blocks(i)) blocks.insert(problem.block_name(b));
  CHECK(blocks == std::set<std::string>{"camera.cam", "mount.m1.lever"});
  // The a priori covariance is the carried one of the kept components.
  const auto covariance = problem.covariance(i);
  REQUIRE(covariance.rows() == 5);
  CHECK(covariance(0, 1) == block.calibration->covariance(0, 1));
  CHECK(covariance(4, 4) == block.calibration->covariance(5, 5));
  // The kept components are unknowns; k1 stays fixed.
  const auto camera = built.camera[0];
  CHECK(problem.state(camera, 0) == alidade::lsq::ComponentState::free);
  CHECK(problem.state(camera, 3) == alidade::lsq::ComponentState::fixed);
}

TEST_CASE("calibration prior: a covariance that is not positive definite names the file",
          "[calibration_prior]") {
  Block block = carried_block();
  // c and x0 correlated by 2: no covariance matrix.
  block.calibration->covariance(0, 1) = block.calibration->covariance(1, 0) = 2 * 2e-6 * 1e-6;
  CHECK_THROWS_WITH(build_problem(block),
                    Catch::Contains("not positive definite") && Catch::Contains("cal/result.json"));
}
