// The parameter catalogue: block names built from IDs and parsed back (IDs
// with dots included), the components a name denotes (a component, a block,
// a part of a block), the families a camera name cannot choose between, and
// the blocks the problem builder creates from it.
#include "alidade/models/parameters/parameter_catalogue.hpp"
#include "alidade/models/problem_builder.hpp"

#include <catch2/catch.hpp>

#include <set>
#include <string>

using namespace alidade::models;

namespace {

std::vector<std::string> completions(std::string_view name) {
  std::vector<std::string> out;
  for (const NamedComponent& c : named_components(name)) out.push_back(c.completion);
  return out;
}

}  // namespace

TEST_CASE("parameter catalogue: the catalogue lists every family once, in its order") {
  std::set<std::string> patterns_with_components;
  for (std::size_t i = 0; i < parameter_catalogue().size(); ++i) {
    const ParameterFamily& family = parameter_catalogue()[i];
    CHECK(static_cast<std::size_t>(family.id) == i);
    CHECK(&parameter_family(family.id) == &family);
    CHECK(family.size() > 0);
    CHECK(static_cast<int>(family.component_names()->size()) == family.size());
  }
}

TEST_CASE("parameter catalogue: block names are built from IDs and parsed back") {
  const ParameterFamily& lever = parameter_family(ParameterFamilyId::mount_lever);
  CHECK(lever.block_name("m1") == "mount.m1.lever");
  CHECK(lever.instance_of("mount.m1.lever") == "m1");
  // An ID holding dots and the family's own words.
  CHECK(lever.block_name("rear.lever") == "mount.rear.lever.lever");
  CHECK(lever.instance_of("mount.rear.lever.lever") == "rear.lever");
  CHECK_FALSE(lever.instance_of("mount..lever").has_value());  // empty ID
  CHECK_FALSE(lever.instance_of("mount.m1.boresight").has_value());
  const ParameterFamily& shift = parameter_family(ParameterFamilyId::gps_drift_shift);
  CHECK(shift.block_name("strip.7") == "gps_drift.strip.7.shift");
  CHECK(shift.instance_of("gps_drift.strip.7.shift") == "strip.7");
  const ParameterFamily& datum = parameter_family(ParameterFamilyId::datum);
  CHECK(datum.block_name("ignored") == "datum");
  CHECK(datum.instance_of("datum") == "");
  CHECK_FALSE(datum.instance_of("datum.shift").has_value());
}

TEST_CASE("parameter catalogue: a name denotes a component, a block or a part of a block") {
  const auto one = named_components("mount.m1.boresight.phi");
  REQUIRE(one.size() == 1);
  CHECK(one[0].family->id == ParameterFamilyId::mount_boresight);
  CHECK(one[0].instance == "m1");
  CHECK(one[0].component == 1);
  CHECK(one[0].completion.empty());
  CHECK(completions("mount.m1.lever") == std::vector<std::string>{".x", ".y", ".z"});
  CHECK(completions("photo.1001") ==
        std::vector<std::string>{".X", ".Y", ".Z", ".omega", ".phi", ".kappa"});
  CHECK(completions("datum.shift") == std::vector<std::string>{".x", ".y", ".z"});
  CHECK(completions("datum.rotation") == std::vector<std::string>{".x", ".y", ".z"});
  CHECK(named_components("datum.rotation.z")[0].component == 6);
  CHECK(named_components("mount.m1.sync")[0].family->id == ParameterFamilyId::mount_sync);
  CHECK(named_components("imu_drift.s.1.rate.heading")[0].instance == "s.1");
  // A camera block is Brown's or Ebner's: only its parameters are named.
  CHECK(named_components("camera.rmk").empty());
  CHECK(named_components("camera.rmk.k1")[0].family->id == ParameterFamilyId::camera_brown);
  CHECK(named_components("camera.dmc.b12")[0].family->id == ParameterFamilyId::camera_ebner);
  for (const char* unknown : {"mount.m1", "datum.bogus", "camera..c", "lever", "photo."}) {
    INFO(unknown);
    CHECK(named_components(unknown).empty());
  }
}

TEST_CASE("parameter catalogue: each component has its quantity") {
  CHECK(quantity_of_parameter("mount.m1.boresight.kappa") == Quantity::angle);
  CHECK(quantity_of_parameter("imu_drift.block.rate.roll") == Quantity::angular_rate);
  CHECK(quantity_of_parameter("gps_drift.block.velocity.z") == Quantity::velocity);
  CHECK(quantity_of_parameter("datum.scale") == Quantity::scale);
  CHECK(quantity_of_parameter("camera.rmk.c") == Quantity::image_length);
  CHECK(quantity_of_parameter("camera.rmk.k3") == Quantity::per_image_6);
  CHECK(quantity_of_parameter("camera.dmc.b3") == Quantity::image_correction);
  CHECK(quantity_of_parameter("mount.m1.sync") == Quantity::time);
  CHECK_FALSE(quantity_of_parameter("mount.m1.lever").has_value());  // three components
}

// Two cameras (Brown, Ebner), two mounts, GPS drifts per strip (shift
// estimated), IMU drifts for the block (heading rate estimated), the datum
// scale estimated; one photo with its approximate orientation.
Block two_mount_block() {
  Block block;
  block.cameras.resize(2);
  block.cameras[0].id = "rmk";
  block.cameras[1].id = "dmc";
  block.cameras[1].calibration = CalibrationModel::ebner;
  block.mounts.resize(2);
  block.mounts[0].id = "m1";
  block.mounts[1].id = "m2";
  block.mounts[1].camera = 1;
  block.mounts[1].boresight_rad = {0.001, -0.002, 0.003};
  block.strips.resize(2);
  block.strips[0].id = "s1";
  block.strips[1].id = "s2";
  block.photos.resize(1);
  block.photos[0].id = "p1";
  block.photos[0].eo = std::array<double, 6>{0, 0, 1000, 0, 0, 0};
  block.gps_drift.scope = DriftScope::strip;
  block.gps_drift.shift = true;
  block.imu_drift.scope = DriftScope::block;
  block.imu_drift.rate = true;
  block.imu_drift.angles = {false, false, true};
  block.datum.scale = true;
  return block;
}

TEST_CASE("parameter catalogue: the builder creates the auxiliary blocks owner by owner") {
  const BlockProblem built = build_problem(two_mount_block());
  const auto& problem = built.problem;
  std::vector<std::string> names;
  for (alidade::lsq::BlockId b = 0; b < problem.block_count(); ++b)
    names.push_back(problem.block_name(b));
  // Per owner, instance by instance, its families in catalogue order; then the photo.
  const std::vector<std::string> expected = {"camera.rmk",
                                             "camera.dmc",
                                             "mount.m1.lever",
                                             "mount.m1.boresight",
                                             "mount.m1",
                                             "mount.m2.lever",
                                             "mount.m2.boresight",
                                             "mount.m2",
                                             "gps_drift.s1.shift",
                                             "gps_drift.s1.velocity",
                                             "gps_drift.s2.shift",
                                             "gps_drift.s2.velocity",
                                             "imu_drift.block.offset",
                                             "imu_drift.block.rate",
                                             "datum",
                                             "photo.p1"};
  CHECK(names == expected);
  CHECK(problem.block_size(built.camera[0]) == 8);   // Brown
  CHECK(problem.block_size(built.camera[1]) == 15);  // Ebner
  CHECK(problem.values(built.boresight[1])[2] == 0.003);
  using alidade::lsq::ComponentState;
  CHECK(problem.state(built.gps_shift[1], 0) == ComponentState::free);
  CHECK(problem.state(built.gps_velocity[1], 0) == ComponentState::fixed);
  CHECK(problem.state(built.imu_rate[0], 2) == ComponentState::free);
  CHECK(problem.state(built.imu_rate[0], 0) == ComponentState::fixed);
  CHECK(problem.state(built.datum, 3) == ComponentState::free);   // scale
  CHECK(problem.state(built.datum, 0) == ComponentState::fixed);  // shift.x
  for (alidade::lsq::BlockId b = 0; b < problem.block_count(); ++b)
    for (int c = 0; c < problem.block_size(b); ++c) {
      INFO(problem.component_name(b, c));
      CHECK(named_components(problem.component_name(b, c)).size() == 1);
    }
}
