// Tests of models/observations/observation_kind: the registry's descriptions
// against the documented full sets and units (docs/project-format.md), and
// their photo, point, component and group lookups, data sizes and observed
// values against a block built by hand and the lsq problem the problem
// builder makes of it.
#include "alidade/models/observations/observation_kind.hpp"

#include "alidade/models/block.hpp"
#include "alidade/models/pipeline/result_assembly.hpp"
#include "alidade/models/problem_builder.hpp"

#include <catch2/catch.hpp>

#include <map>
#include <numbers>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

using namespace alidade::models;

namespace {

// Two photos of one strip, a tie point and a control point with a fixed
// height, each point in both photos; a full and a height-only GPS epoch, a
// full and a roll-less IMU epoch.
Block hand_built_block() {
  Block block;
  block.cameras.resize(1);
  block.cameras[0].id = "cam";
  block.cameras[0].c = 0.15;
  block.mounts.resize(1);
  block.mounts[0].id = "m1";
  block.mounts[0].camera = 0;
  block.strips.resize(1);
  block.strips[0].id = "s1";
  block.photos.resize(2);
  for (int p = 0; p < 2; ++p) {
    block.photos[p].id = p == 0 ? "p1" : "p2";
    block.photos[p].mount = 0;
    block.photos[p].strip = 0;
    block.photos[p].t_s = p;
    block.photos[p].eo = std::array<double, 6>{500.0 * p, 0, 1000, 0, 0, 0};
  }
  block.points.resize(2);
  block.points[0].id = "t1";
  block.points[0].approx = Eigen::Vector3d(250, 100, 0);
  block.points[1].id = "c1";
  block.points[1].kind = PointKind::control;
  block.points[1].given = Eigen::Vector3d(250, -100, 0);
  block.points[1].observed = {true, true, true};
  block.points[1].sigma_m = Eigen::Vector3d(0.02, 0.02, 0);
  for (const int point : {0, 1})
    for (const int photo : {0, 1}) {
      ImageObservation& image = block.images.emplace_back();
      image.photo = photo;
      image.point = point;
      image.xy_m = {0.01, 0.02};
    }
  block.gps.resize(2);
  block.imu.resize(2);
  for (int p = 0; p < 2; ++p) {
    block.gps[p].photo = p;
    block.gps[p].position_m = {500.0 * p, 0, 1001};
    block.imu[p].photo = p;
  }
  block.gps[1].observed = {false, false, true};
  block.imu[1].observed = {false, true, true};
  return block;
}

// The hand-built block with a weighted calibration carrying the camera
// constant and the lever arm's z (uncorrelated, 2 um and 1 cm): an
// observation of every kind. The control point's approximation is its given
// position, so that its parameters start there whatever it is given.
Block block_with_every_kind() {
  Block block = hand_built_block();
  block.points[1].approx = block.points[1].given;
  CalibrationCarryOver carried;
  carried.file = "cal/result.json";
  carried.weighted = true;
  carried.names = {"camera.cam.c", "mount.m1.lever.z"};
  carried.values = Eigen::Vector2d(0.15, 0.0);
  carried.covariance = Eigen::Vector2d(4e-12, 1e-4).asDiagonal();
  block.calibration = carried;
  return block;
}

// The residual of every observation of the problem built from `block`.
std::vector<Eigen::VectorXd> residuals_of(const Block& block) {
  const BlockProblem built = build_problem(block);
  std::vector<Eigen::VectorXd> residuals;
  for (alidade::lsq::ObservationId i = 0; i < built.problem.observation_count(); ++i) {
    Eigen::VectorXd v(built.problem.residual_size(i));
    REQUIRE(built.problem.evaluate(i, v.data(), nullptr));
    residuals.push_back(v);
  }
  return residuals;
}

// Whether the parameter block `name` is of `family`, where a segment ID or
// SCOPE of the family stands for any one segment (models/problem_builder.hpp).
bool of_family(const std::string& name, const std::string& family) {
  const auto segments = [](const std::string& text) {
    std::vector<std::string> parts(1);
    for (const char c : text) {
      if (c == '.')
        parts.emplace_back();
      else
        parts.back().push_back(c);
    }
    return parts;
  };
  const auto a = segments(name), b = segments(family);
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (b[k] != "ID" && b[k] != "SCOPE" && a[k] != b[k]) return false;
  return true;
}

}  // namespace

TEST_CASE("observation kinds: distinct names, the documented full sets and units") {
  // docs/project-format.md: the component names of residuals.csv and of
  // "components" in result.json; the units of report.txt.
  const std::map<std::string, std::vector<std::string>> full_sets = {
      {"image", {"x", "y"}},
      {"gps", {"X", "Y", "Z"}},
      {"imu", {"roll", "pitch", "heading"}},
      {"control", {"X", "Y", "Z"}},
      {"calibration", {}}};  // the carried parameters (calibration_prior_test.cpp)
  // The quantities of the residuals (shown in um, m, arcsec: io/report/display_units.hpp);
  // the calibration prior's components each have their parameter's (calibration_prior_test.cpp).
  const std::map<std::string, Quantity> units = {{"image", Quantity::image_correction},
                                                 {"gps", Quantity::length},
                                                 {"imu", Quantity::angle},
                                                 {"control", Quantity::length},
                                                 {"calibration", Quantity::length}};
  std::set<std::string> names, groups;
  for (const ObservationKind kind : observation_kinds()) {
    const ObservationKindInfo& info = describe(kind);
    INFO(info.name);
    names.insert(info.name);
    groups.insert(info.group);
    CHECK(std::string(observation_kind_name(kind)) == info.name);
    REQUIRE(full_sets.count(info.name) == 1);
    const std::vector<std::string> components(info.components.begin(), info.components.end());
    CHECK(components == full_sets.at(info.name));
    CHECK(info.full_size() == static_cast<int>(components.size()));
    CHECK(std::string(info.component_name(-1)) == "?");
    CHECK(std::string(info.component_name(info.full_size())) == "?");
    CHECK(info.unit == units.at(info.name));
  }
  CHECK(names.size() == observation_kinds().size());
  CHECK(names.size() == full_sets.size());
  CHECK(groups.size() == names.size());
}

TEST_CASE("observation kinds: groups are named by their kind") {
  CHECK(std::string(describe_group("image.cam").name) == "image");
  CHECK(std::string(describe_group("gps").name) == "gps");
  CHECK(std::string(describe_group("imu").name) == "imu");
  CHECK(std::string(describe_group("control").name) == "control");
  CHECK_THROWS_AS(describe_group("imagery"), std::invalid_argument);
  CHECK_THROWS_AS(describe_group("gps2"), std::invalid_argument);
}

TEST_CASE("observation kinds: photo and point lookup agree with the hand-built block") {
  const Block block = hand_built_block();
  const ObservationKindInfo& image = describe(ObservationKind::image);
  for (std::size_t i = 0; i < block.images.size(); ++i) {
    CHECK(image.photo(block, static_cast<int>(i)) == block.images[i].photo);
    CHECK(image.point(block, static_cast<int>(i)) == block.images[i].point);
  }
  const ObservationKindInfo& gps = describe(ObservationKind::gps);
  const ObservationKindInfo& imu = describe(ObservationKind::imu);
  for (const int k : {0, 1}) {
    CHECK(gps.photo(block, k) == k);
    CHECK(gps.point(block, k) == -1);
    CHECK(imu.photo(block, k) == k);
    CHECK(imu.point(block, k) == -1);
  }
  const ObservationKindInfo& control = describe(ObservationKind::control);
  CHECK(control.photo(block, 1) == -1);
  CHECK(control.point(block, 1) == 1);
  // Indices that are not observations of the block name nothing.
  for (const ObservationKind kind : observation_kinds()) {
    CHECK(describe(kind).photo(block, 99) == -1);
    CHECK(describe(kind).point(block, -1) == -1);
  }
  std::string photo, point;
  describe_source(block, {ObservationKind::image, 2}, photo, point);
  CHECK(photo == "p1");
  CHECK(point == "c1");
  photo.clear(), point.clear();
  describe_source(block, {ObservationKind::gps, 1}, photo, point);
  CHECK(photo == "p2");
  CHECK(point.empty());
  photo.clear(), point.clear();
  describe_source(block, {ObservationKind::control, 1}, photo, point);
  CHECK(photo.empty());
  CHECK(point == "c1");
  CHECK(image.ray);
  CHECK_FALSE(gps.ray);
  CHECK_FALSE(imu.ray);
  CHECK_FALSE(control.ray);
}

TEST_CASE("observation kinds: position kinds give the observed frame coordinates") {
  const Block block = hand_built_block();
  for (const ObservationKind kind : observation_kinds()) {
    const ObservationKindInfo& info = describe(kind);
    // Exactly the position quantities say where they are observed (the map
    // frame converts their residuals with the Jacobian there).
    CHECK((info.frame_position != nullptr) == (info.quantity == ObservedQuantity::position));
    if (info.frame_position) CHECK_FALSE(info.frame_position(block, 99));
  }
  const ObservationKindInfo& gps = describe(ObservationKind::gps);
  for (const int k : {0, 1}) CHECK(*gps.frame_position(block, k) == block.gps[k].position_m);
  CHECK(*describe(ObservationKind::control).frame_position(block, 1) == block.points[1].given);
}

TEST_CASE("observation kinds: components, groups and blocks agree with the built problem") {
  const Block block = hand_built_block();
  const BlockProblem built = build_problem(block);
  const auto& problem = built.problem;
  // Residual rows as docs/project-format.md defines them for this block.
  const std::map<std::pair<std::string, int>, std::vector<int>> expected_rows = {
      {{"image", 0}, {0, 1}},  {{"image", 1}, {0, 1}},  {{"image", 2}, {0, 1}},
      {{"image", 3}, {0, 1}},  {{"gps", 0}, {0, 1, 2}}, {{"gps", 1}, {2}},
      {{"imu", 0}, {0, 1, 2}}, {{"imu", 1}, {1, 2}},    {{"control", 1}, {0, 1}}};
  REQUIRE(problem.observation_count() == static_cast<std::int64_t>(expected_rows.size()));
  for (alidade::lsq::ObservationId i = 0; i < problem.observation_count(); ++i) {
    const ObservationSource& source = built.source[i];
    const ObservationKindInfo& info = describe(source.kind);
    INFO(info.name << " " << source.index);
    const std::vector<int> rows = info.observed(block, source.index);
    CHECK(rows == expected_rows.at({info.name, source.index}));
    CHECK(static_cast<int>(rows.size()) == problem.residual_size(i));
    const std::string group = problem.group_name(problem.observation(i).group);
    CHECK(&describe_group(group) == &info);
    // Every block the observation refers to is its photo, its point or one
    // of the kind's auxiliary families, and its photo and point are there.
    const int photo = info.photo(block, source.index), point = info.point(block, source.index);
    std::set<std::string> blocks;
    for (const alidade::lsq::BlockId b : problem.observation_blocks(i))
      blocks.insert(problem.block_name(b));
    if (photo >= 0) CHECK(blocks.erase("photo." + block.photos[photo].id) == 1);
    if (point >= 0) CHECK(blocks.erase("point." + block.points[point].id) == 1);
    for (const std::string& name : blocks) {
      INFO(name);
      bool known = false;
      for (const char* family : info.auxiliary) known = known || of_family(name, family);
      CHECK(known);
    }
  }
}

TEST_CASE("observation kinds: every registered kind gives every entry of its description") {
  for (const ObservationKindRegistration& registration : kObservationKindRegistry) {
    const ObservationKindInfo& info = registration.describe();
    INFO(static_cast<int>(registration.kind));
    CHECK(&describe(registration.kind) == &info);
    CHECK(info.name != nullptr);
    CHECK(info.group != nullptr);
    CHECK(info.photo != nullptr);
    CHECK(info.point != nullptr);
    CHECK(info.observed != nullptr);
    CHECK(info.observed_value != nullptr);
    CHECK(info.set_observed_value != nullptr);
    CHECK(info.data_size != nullptr);
    // A block-dependent full set gives its size, names and units together.
    CHECK((info.block_full_size != nullptr) == (info.block_component_name != nullptr));
    CHECK((info.block_full_size != nullptr) == (info.block_component_unit != nullptr));
  }
}

TEST_CASE("observation kinds: data sizes and naming IDs agree with the built problem") {
  const Block block = block_with_every_kind();
  const BlockProblem built = build_problem(block);
  const auto& problem = built.problem;
  std::set<ObservationKind> kinds;
  for (alidade::lsq::ObservationId i = 0; i < problem.observation_count(); ++i) {
    const ObservationSource& source = built.source[i];
    const ObservationKindInfo& info = describe(source.kind);
    INFO(info.name << " " << source.index);
    kinds.insert(source.kind);
    const int data_size = info.data_size(block, source.index);
    CHECK(data_size == problem.model(problem.observation(i).model).data_size());
    CHECK(data_size == static_cast<int>(problem.observation_data(i).size()));
    CHECK(info.named_by_photo == (info.photo(block, source.index) >= 0));
    CHECK(info.named_by_point == (info.point(block, source.index) >= 0));
  }
  CHECK(kinds.size() == observation_kinds().size());  // the block has every kind
}

TEST_CASE("observation kinds: the observed value is the one the model's residual subtracts") {
  // Each residual is computed minus observed: raising the observed value of
  // one row by delta lowers that row's residual by delta and leaves the
  // others. The hand-built block is in a local frame with an undistorted
  // camera, so every model is exactly linear in its observed values. The
  // margin, 1e-11 (1e-8 of delta), is a hundred times the rounding of a
  // residual of coordinates up to 1000 m (ulp 1.1e-13).
  const double delta = 1e-3;
  const Block block = block_with_every_kind();
  const BlockProblem built = build_problem(block);
  const std::vector<Eigen::VectorXd> before = residuals_of(block);
  for (alidade::lsq::ObservationId i = 0; i < built.problem.observation_count(); ++i) {
    const ObservationSource& source = built.source[i];
    const ObservationKindInfo& info = describe(source.kind);
    const std::vector<int> rows = info.observed(block, source.index);
    for (std::size_t r = 0; r < rows.size(); ++r) {
      INFO(info.name << " " << source.index << " row " << r);
      Block shifted = block;
      const double value = info.observed_value(block, source.index, rows[r]);
      info.set_observed_value(shifted, source.index, rows[r], value + delta);
      CHECK(info.observed_value(shifted, source.index, rows[r]) == value + delta);
      const Eigen::VectorXd change = residuals_of(shifted)[i] - before[i];
      for (Eigen::Index k = 0; k < change.size(); ++k)
        CHECK(change(k) == Approx(k == static_cast<Eigen::Index>(r) ? -delta : 0).margin(1e-11));
    }
  }
}
