// `calibration FILE weighted` in the adjustment: the carried camera and
// mount as one correlated prior (models/observations/calibration_prior.hpp),
// checked against two independent formulations:
//
//  - with a diagonal carried covariance, per-parameter priors written as
//    `estimate NAME sigma.NAME=` requests (lsq's component priors) give the
//    same normal equations, hence the same estimates and sigmas;
//  - sequential = joint: a calibration block adjusted alone, its result
//    carried weighted into a production block, gives the auxiliary
//    parameters of one adjustment of both blocks sharing camera and mount.
//
// The blocks are those of tests/system/georeference_chain_test.cpp (the
// OEEPE-like calibration, a 1:8000 production block), without drifts so
// that the two blocks share exactly the camera and the mount, in
// `frame utm model=plane` so that the joint block's larger extent changes no
// map frame.
#include "alidade/io/project/calibration_carry_over.hpp"
#include "alidade/io/report/report_text.hpp"
#include "alidade/io/report/result_json.hpp"
#include "alidade/models/pipeline/adjust_block.hpp"
#include "io/formats/scratch_directory.hpp"
#include "system/calibration_spec.hpp"
#include "system/stored_calibration.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace alidade::testing {
namespace {

models::SimulationSpec plane(models::SimulationSpec spec) {
  spec.frame.utm_model = models::UtmModel::plane;
  spec.gps_drift_scope = models::DriftScope::none;
  spec.gps_shift_m.clear();
  spec.imu_drift_scope = models::DriftScope::none;
  spec.imu_rate_rad_s.clear();
  return spec;
}

models::SimulationSpec calibration_truth() {
  return plane(calibration_spec());
}

models::SimulationSpec production_spec(std::uint32_t seed) {
  models::SimulationSpec spec = calibration_truth();
  spec.title = "production block";
  spec.seed = seed;
  models::FlightSpec flight;
  flight.photo_scale = 8000;
  flight.strips = 4;
  flight.photos_per_strip = 8;
  flight.velocity_m_s = {60};
  spec.flights = {flight};
  return spec;
}

// c, x0, y0, lever arm and boresight free; k1..p2 and the sync stay fixed.
void free_camera_and_mount(models::Block& block) {
  for (const char* name :
       {"camera.cam.c", "camera.cam.x0", "camera.cam.y0", "mount.m1.lever", "mount.m1.boresight"})
    block.estimates.push_back({name, std::nullopt, {}});
}

models::Block calibration_block() {
  models::Block block = models::simulate(calibration_truth()).block;
  free_camera_and_mount(block);
  return block;
}

// The calibration's result.json, adjusted once per test process, in a
// directory of the process's own (ctest runs the test cases of this file as
// processes side by side).
const std::string& stored_calibration() {
  static const testing::ScratchDirectory directory("alidade-prior-calibration");
  static const std::string path = write_calibration_result(calibration_block(), directory);
  return path;
}

models::Block production_block(std::uint32_t seed, bool weighted) {
  models::Block block = models::simulate(production_spec(seed)).block;
  io::CalibrationRequest request;
  request.file = stored_calibration();
  request.weighted = weighted;
  io::carry_calibration(request, "production", block);
  return block;
}

const models::ParameterResult& parameter(const models::AdjustmentResult& result,
                                         const std::string& name) {
  for (const auto& p : result.parameters)
    if (p.name == name) return p;
  FAIL("no parameter " << name);
  throw;
}

const std::vector<std::string> kCarriedFree = {"camera.cam.c",
                                               "camera.cam.x0",
                                               "camera.cam.y0",
                                               "mount.m1.lever.x",
                                               "mount.m1.lever.y",
                                               "mount.m1.lever.z",
                                               "mount.m1.boresight.omega",
                                               "mount.m1.boresight.phi",
                                               "mount.m1.boresight.kappa"};

// Block `b` appended to block `a` with its photos, points and strips renamed
// (prefix "p."), sharing a's cameras and mounts (the same IDs in both).
models::Block joint_block(models::Block a, const models::Block& b) {
  const int photos = static_cast<int>(a.photos.size());
  const int points = static_cast<int>(a.points.size());
  const int strips = static_cast<int>(a.strips.size());
  for (models::Strip strip : b.strips) {
    strip.id = "p." + strip.id;
    a.strips.push_back(strip);
  }
  for (models::Photo photo : b.photos) {
    photo.id = "p." + photo.id;
    if (photo.strip >= 0) photo.strip += strips;
    a.photos.push_back(photo);
  }
  for (models::Point point : b.points) {
    point.id = "p." + point.id;
    a.points.push_back(point);
  }
  for (models::ImageObservation image : b.images) {
    image.photo += photos;
    image.point += points;
    a.images.push_back(image);
  }
  for (models::GpsObservation gps : b.gps) {
    gps.photo += photos;
    a.gps.push_back(gps);
  }
  for (models::ImuObservation imu : b.imu) {
    imu.photo += photos;
    a.imu.push_back(imu);
  }
  return a;
}

}  // namespace

TEST_CASE("a diagonal carried covariance equals sigma.NAME= priors", "[system][calibration]") {
  models::Block weighted = production_block(31, true);
  models::CalibrationCarryOver& carried = *weighted.calibration;
  carried.covariance = Eigen::MatrixXd(carried.covariance.diagonal().asDiagonal());
  // The second formulation: the calibration as given values, each carried
  // parameter of positive variance weighted by `estimate NAME sigma.NAME=`.
  models::Block priors = weighted;
  priors.calibration->weighted = false;
  int weighted_count = 0;
  for (std::size_t i = 0; i < carried.names.size(); ++i) {
    const double variance = carried.covariance(Eigen::Index(i), Eigen::Index(i));
    if (variance <= 0) continue;
    priors.estimates.push_back({carried.names[i], std::sqrt(variance), {}});
    ++weighted_count;
  }
  REQUIRE(weighted_count == 9);  // c x0 y0, lever arm, boresight; k1..p2 and sync held fixed
  const auto a = models::adjust_block(weighted, {});
  const auto b = models::adjust_block(priors, {});
  REQUIRE(a.summary.converged());
  REQUIRE(b.summary.converged());
  // Both solve the same normal equations (the prior's whitened row of each
  // component is 1 / sigma, the component prior's too) from the same start:
  // they differ by the order of the sums only, about 1e-13 relative in the
  // normal matrix. 1e-9 relative in sigma0 and the sigmas and 1e-6 sigma in
  // the estimates (a cost tolerance of 1e-8 stops both at the same
  // iteration) leave three or more orders of magnitude for that.
  CHECK(a.summary.sigma0 == Approx(b.summary.sigma0).epsilon(1e-9));
  REQUIRE(a.parameters.size() == b.parameters.size());
  for (std::size_t k = 0; k < a.parameters.size(); ++k) {
    const auto& p = a.parameters[k];
    const auto& q = b.parameters[k];
    REQUIRE(p.name == q.name);
    INFO(p.name << " " << p.value << " +- " << p.sigma << " vs " << q.value << " +- " << q.sigma);
    CHECK(p.state == q.state);
    CHECK(p.sigma == Approx(q.sigma).epsilon(1e-9));
    CHECK(std::fabs(p.value - q.value) <= 1e-6 * std::max(p.sigma, 1e-12));
  }
  // The prior is one observation of the 9 components in its own group,
  // v = estimate - carried value.
  const auto group = std::find_if(a.groups.begin(), a.groups.end(),
                                  [](const auto& g) { return g.name == "calibration"; });
  REQUIRE(group != a.groups.end());
  CHECK(group->count == 9);
  CHECK(group->redundancy > 0);
  CHECK(group->redundancy < 9);
  const auto prior = std::find_if(a.observations.begin(), a.observations.end(), [](const auto& o) {
    return o.kind == models::ObservationKind::calibration;
  });
  REQUIRE(prior != a.observations.end());
  REQUIRE(prior->residual.size() == 9);
  for (std::size_t r = 0; r < 9; ++r) {
    const auto c = static_cast<Eigen::Index>(prior->components[r]);
    const auto& p = parameter(a, carried.names[static_cast<std::size_t>(c)]);
    // v = x - x_cal, in double precision of values of order 1 (c, lever arm).
    CHECK(prior->residual[r] == Approx(p.value - carried.values(c)).margin(1e-12));
  }
}

TEST_CASE("sequential adjustment with a weighted calibration equals the joint adjustment",
          "[system][calibration]") {
  models::Block production = production_block(32, true);
  // The identity is one of the a priori weights: the joint adjustment weights
  // the calibration block's observations with their a priori sigmas, so the
  // carried covariance must be the calibration's cofactors (sigma0 = 1 a
  // priori), not sigma0_cal^2 times them, which scales that weight by the
  // calibration's own estimate.
  const double sigma0_cal = [] {
    static const auto result = models::adjust_block(calibration_block(), {});
    return result.summary.sigma0;
  }();
  INFO("calibration sigma0 " << sigma0_cal);
  production.calibration->covariance /= sigma0_cal * sigma0_cal;
  const auto sequential = models::adjust_block(production, {});
  // The joint block: the calibration block with the production block's
  // photos, points and observations, the calibration's nominal camera and
  // mount as given values (the sequential start is the carried values).
  models::Block alone = models::simulate(production_spec(32)).block;
  const models::Block joint_input = joint_block(calibration_block(), alone);
  const auto joint = models::adjust_block(joint_input, {});
  const auto production_alone = [&] {
    models::Block block = alone;
    free_camera_and_mount(block);
    return models::adjust_block(block, {});
  }();
  const auto calibration_alone = models::adjust_block(calibration_block(), {});
  REQUIRE(sequential.summary.converged());
  REQUIRE(joint.summary.converged());
  REQUIRE(production_alone.summary.converged());
  for (const std::string& name : kCarriedFree) {
    const auto& s = parameter(sequential, name);
    const auto& j = parameter(joint, name);
    // Cofactors: sigma / sigma0 of each run (the two runs' sigma0 differ by
    // the calibration's v^T P v and redundancy, which the prior condenses).
    const double q_s = s.sigma / sequential.summary.sigma0;
    const double q_j = j.sigma / joint.summary.sigma0;
    INFO(name << ": sequential " << s.value << " +- " << q_s << ", joint " << j.value << " +- "
              << q_j << ", production alone +- "
              << parameter(production_alone, name).sigma / production_alone.summary.sigma0
              << ", calibration alone +- "
              << parameter(calibration_alone, name).sigma / calibration_alone.summary.sigma0);
    CHECK(s.state == models::ParameterState::weighted);
    // The identity is exact for a linear model. Here the calibration's
    // normal equations enter the sequential run linearised at the
    // calibration's own solution, the joint run's at the joint solution:
    // the two differ by about one sigma of the auxiliary parameters (a few
    // um in c, centimetres in the lever arm, arc-seconds in the
    // boresight), which changes the collinearity Jacobians by a relative
    // 1e-5 or less (those shifts over a 153 mm principal distance and
    // 1-2 km flying heights). The estimates then agree to 1e-3 sigma and
    // the cofactors to 1e-3 relative, with ample margin.
    CHECK(std::fabs(s.value - j.value) < 1e-3 * q_j);
    CHECK(q_s == Approx(q_j).epsilon(1e-3));
    // Both blocks together determine the parameters better than either.
    CHECK(q_j < parameter(calibration_alone, name).sigma / calibration_alone.summary.sigma0);
    CHECK(q_j < parameter(production_alone, name).sigma / production_alone.summary.sigma0);
  }
}

TEST_CASE("the calibration prior in report.txt, its group and its errors",
          "[system][calibration]") {
  models::Block block = production_block(33, true);
  SECTION("report.txt and result.json show the calibration group and the prior's residuals") {
    const auto result = models::adjust_block(block, {});
    REQUIRE(result.summary.converged());
    std::ostringstream report, json;
    io::write_report(result, report);
    io::write_result_json(result, json);
    INFO(report.str());
    CHECK_THAT(report.str(), Catch::Contains("calibration  ") && Catch::Contains("camera.cam.c"));
    CHECK_THAT(json.str(), Catch::Contains("{\"kind\":\"calibration\",\"photo\":\"\",\"point\":"
                                           "\"\",\"components\":[\"camera.cam.c\""));
    CHECK_THAT(json.str(), Catch::Contains("\"group\": \"calibration\""));
  }
  SECTION("fix drops a carried parameter from the prior: it keeps its carried value") {
    block.fixes.push_back({"mount.m1.lever.z", {}});
    const auto result = models::adjust_block(block, {});
    REQUIRE(result.summary.converged());
    const auto& z = parameter(result, "mount.m1.lever.z");
    CHECK(z.state == models::ParameterState::fixed);
    CHECK(z.value == block.mounts[0].lever_m_camera.z());
    CHECK(parameter(result, "mount.m1.lever.x").state == models::ParameterState::weighted);
    const auto group = std::find_if(result.groups.begin(), result.groups.end(),
                                    [](const auto& g) { return g.name == "calibration"; });
    REQUIRE(group != result.groups.end());
    CHECK(group->count == 8);
  }
  SECTION("a covariance that is not positive definite is an error naming the file") {
    models::CalibrationCarryOver& carried = *block.calibration;
    // c and x0 with a correlation of 2.
    const double s = std::sqrt(carried.covariance(0, 0) * carried.covariance(1, 1));
    carried.covariance(0, 1) = carried.covariance(1, 0) = 2 * s;
    CHECK_THROWS_WITH(models::adjust_block(block, {}), Catch::Contains("not positive definite") &&
                                                           Catch::Contains(stored_calibration()));
  }
  SECTION("an estimate request on a carried parameter is an error") {
    block.estimates.push_back({"camera.cam.c", 1e-5, {}});
    CHECK_THROWS_WITH(models::adjust_block(block, {}), Catch::Contains("camera.cam.c"));
  }
  SECTION("fix names a photo, a point or a carried parameter") {
    block.fixes.push_back({"gps_drift.block.shift", {}});
    CHECK_THROWS_WITH(models::adjust_block(block, {}),
                      Catch::Contains("fix takes photos, points and the parameters"));
  }
}

}  // namespace alidade::testing
