// The production chain of the ICC paper (sections 3.1 and 4): a calibration
// block adjusted for camera, lever arm, boresight and heading drift; its
// result.json carried to production blocks flown at another height with the
// calibration's true camera and mount; direct georeferencing of those
// blocks checked at their check points (given = truth) against the
// precision the run predicts.
#include "alidade/io/project/calibration_carry_over.hpp"
#include "alidade/io/report/result_json.hpp"
#include "alidade/models/photogrammetry/direct_georeferencing.hpp"
#include "alidade/models/pipeline/adjust_block.hpp"
#include "alidade/models/pipeline/checkpoint_statistics.hpp"
#include "alidade/models/pipeline/georeference_block.hpp"
#include "io/formats/scratch_directory.hpp"
#include "system/calibration_spec.hpp"
#include "system/stored_calibration.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

namespace alidade::testing {
namespace {

// The calibration block without its GPS shift (which no production block
// shares), adjusted for c, x0, y0, lever arm, boresight and heading rates.
models::SimulationSpec calibration_truth() {
  models::SimulationSpec spec = calibration_spec();
  spec.gps_drift_scope = models::DriftScope::none;
  spec.gps_shift_m.clear();
  return spec;
}

// A single-scale production block at 1:8000 with the calibration's true
// camera and mount (nominal values written in the project), no drift, and
// 25 check points.
models::SimulationSpec production_spec(std::uint32_t seed) {
  models::SimulationSpec spec = calibration_truth();
  spec.title = "production block";
  spec.seed = seed;
  spec.imu_drift_scope = models::DriftScope::none;
  spec.imu_rate_rad_s.clear();
  models::FlightSpec flight;
  flight.photo_scale = 8000;
  flight.strips = 4;
  flight.photos_per_strip = 8;
  flight.velocity_m_s = {60};
  spec.flights = {flight};
  spec.check_points = 25;
  return spec;
}

// The calibration's result.json, adjusted once per test process, in a
// directory of the process's own (ctest runs the test cases of this file as
// processes side by side).
const std::string& stored_calibration() {
  static const testing::ScratchDirectory directory("alidade-chain-calibration");
  static const std::string path = [] {
    models::Block block = models::simulate(calibration_truth()).block;
    free_calibration(block);
    return write_calibration_result(block, directory);
  }();
  return path;
}

models::Block production_block(std::uint32_t seed, bool carry, bool weighted) {
  models::Block block = models::simulate(production_spec(seed)).block;
  if (!carry) return block;
  io::CalibrationRequest request;
  request.file = stored_calibration();
  request.weighted = weighted;
  io::carry_calibration(request, "production", block);
  return block;
}

// Sum over check points of squared differences and predicted variances, per axis.
struct Pooled {
  Eigen::Vector3d observed = Eigen::Vector3d::Zero(), predicted = Eigen::Vector3d::Zero();
  void add(const models::AdjustmentResult& result) {
    for (const auto& c : result.checkpoints) {
      REQUIRE(c.failure.empty());
      observed += c.difference.cwiseAbs2();
      predicted += c.predicted_sigma.cwiseAbs2();
    }
  }
  Eigen::Vector3d ratio() const { return (observed.array() / predicted.array()).sqrt(); }
};

}  // namespace

TEST_CASE("georeference with a carried calibration meets the predicted precision",
          "[system][georeference]") {
  Pooled carried;
  double nominal_rms_h = 0, carried_rms_h = 0;
  for (std::uint32_t seed = 11; seed <= 14; ++seed) {
    const auto with = models::georeference_block(production_block(seed, true, false), "p");
    const auto without = models::georeference_block(production_block(seed, false, false), "p");
    carried.add(with);
    carried_rms_h = std::max(carried_rms_h, with.checkpoint_statistics.difference[2].rms);
    nominal_rms_h = std::max(nominal_rms_h, without.checkpoint_statistics.difference[2].rms);
  }
  const Eigen::Vector3d ratio = carried.ratio();
  INFO("observed / predicted RMS X Y H " << ratio.transpose());
  // 100 check points per axis: the ratio of two RMS has a relative standard
  // deviation of about 1 / sqrt(2 * 100) = 7 % if the predicted sigmas are
  // right; [0.7, 1.3] is the bound, more than 4 of those.
  for (int a = 0; a < 3; ++a) {
    CHECK(ratio(a) > 0.7);
    CHECK(ratio(a) < 1.3);
  }
  // The nominal mount is 8 cm and several arc-minutes off the truth: at
  // 1220 m the heights err by metres, the carried calibration by centimetres.
  INFO("largest RMS H carried " << carried_rms_h << " m, nominal " << nominal_rms_h << " m");
  CHECK(nominal_rms_h > 10 * carried_rms_h);
}

TEST_CASE("a weighted calibration adds its share, as a Monte Carlo of calibrations shows",
          "[system][georeference]") {
  const models::Block plain = production_block(21, true, false);
  const models::Block weighted = production_block(21, true, true);
  const auto predicted_plain = models::georeference_block(plain, "p");
  const auto predicted_weighted = models::georeference_block(weighted, "p");
  // Draws of the calibration from its stored covariance, each georeferenced
  // with the given values: the spread of the intersected check points is
  // the calibration's share, independent of the linear propagation.
  const auto& carried = *weighted.calibration;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(carried.covariance);
  const Eigen::MatrixXd root =
      eigen.eigenvectors() * eigen.eigenvalues().cwiseMax(0).cwiseSqrt().asDiagonal();
  std::mt19937 random(5);
  std::normal_distribution<double> normal;
  constexpr int kDraws = 400;
  const auto& checks = predicted_plain.checkpoints;
  std::vector<Eigen::Vector3d> sum(checks.size(), Eigen::Vector3d::Zero()), sum2 = sum;
  for (int draw = 0; draw < kDraws; ++draw) {
    Eigen::VectorXd z(root.cols());
    for (auto& v : z) v = normal(random);
    const Eigen::VectorXd delta = root * z;
    models::Block block = plain;
    for (Eigen::Index i = 0; i < delta.size(); ++i) {
      const std::string& name = carried.names[i];
      if (name == "camera.cam.c") block.cameras[0].c += delta(i);
      if (name == "camera.cam.x0") block.cameras[0].x0 += delta(i);
      if (name == "camera.cam.y0") block.cameras[0].y0 += delta(i);
      for (int c = 0; c < 3; ++c) {
        if (name == std::string("mount.m1.lever.") + "xyz"[c])
          block.mounts[0].lever_m_camera(c) += delta(i);
        const char* angles[] = {"omega", "phi", "kappa"};
        if (name == std::string("mount.m1.boresight.") + angles[c])
          block.mounts[0].boresight_rad(c) += delta(i);
      }
    }
    const auto dg = models::direct_georeferencing(block);
    for (size_t k = 0; k < checks.size(); ++k) {
      const Eigen::Vector3d d = *dg.check[k].difference_m;
      sum[k] += d;
      sum2[k] += d.cwiseAbs2();
    }
  }
  Eigen::Vector3d empirical = Eigen::Vector3d::Zero(), share = Eigen::Vector3d::Zero();
  for (size_t k = 0; k < checks.size(); ++k) {
    const Eigen::Vector3d mean = sum[k] / kDraws;
    empirical += sum2[k] / kDraws - mean.cwiseAbs2();
    share += predicted_weighted.checkpoints[k].predicted_sigma.cwiseAbs2() -
             checks[k].predicted_sigma.cwiseAbs2();
  }
  const Eigen::Vector3d ratio = (empirical.array() / share.array()).matrix();
  INFO("Monte Carlo / propagated calibration share X Y H " << ratio.transpose());
  // 400 draws: a variance estimate has a relative standard deviation of
  // sqrt(2 / 400) = 7 %; the check points share the draws, so the sum over
  // them is no better: +-25 % is 3.5 of those.
  for (int a = 0; a < 3; ++a) {
    CHECK(share(a) > 0);
    CHECK(ratio(a) > 0.75);
    CHECK(ratio(a) < 1.25);
  }
}

}  // namespace alidade::testing
