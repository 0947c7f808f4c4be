// Statistical reliability of the adjustment on simulated blocks: the
// predicted sigmas of auxiliary parameters against Monte Carlo scatter, the
// expectation of sigma0^2, data snooping of planted blunders, variance
// component estimation of a mis-scaled group and per-strip drift tests.
#include "alidade/models/pipeline/adjust_block.hpp"
#include "system/simulated_adjustment.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

using namespace alidade;
using namespace alidade::models;
using alidade::testing::free_auxiliaries;
using alidade::testing::small_spec;

namespace {

constexpr double kArcmin = std::numbers::pi / 180 / 60;

models::AdjustOptions adjust_options() {
  models::AdjustOptions o;
  o.project = "reliability.adj";
  o.threads = 2;
  return o;
}

std::int64_t residual_components(const models::AdjustmentResult& result) {
  std::int64_t n = 0;
  for (const auto& g : result.groups) n += g.count;
  return n;
}

}  // namespace

// N repetitions of the block (seeds 1..N: new noise, and new aircraft jitter
// about the same flight plan). For each free auxiliary component the
// empirical standard deviation of the estimation error must match the mean
// of the predicted (a posteriori) sigmas. The sampling error of an sd from N
// draws is 1/sqrt(2N); the tolerance is 3 such standard errors.
TEST_CASE("reliability: Monte Carlo scatter of the auxiliary parameters matches their sigmas",
          "[system][reliability]") {
  // N = 200: 1/sqrt(2N) = 5 %, tolerance 15 %. One block costs about 0.15 s
  // of CPU, so the 200 adjustments take about 30 s CPU time.
  constexpr int kN = 200;
  const double tolerance = 3 / std::sqrt(2.0 * kN);
  std::map<std::string, std::vector<double>> errors, sigmas;
  std::vector<double> sigma0_squared;
  double redundancy = 0;
  for (std::uint32_t seed = 1; seed <= kN; ++seed) {
    SimulatedBlock sim = simulate(small_spec(seed));
    free_auxiliaries(sim.block);
    const testing::AdjustedBlock adjusted = testing::adjust(sim.block);
    INFO("seed " << seed << ": " << adjusted.summary.message << adjusted.covariance_error);
    REQUIRE(adjusted.summary.converged());
    REQUIRE(adjusted.covariance);
    for (const auto& e : testing::auxiliary_errors(adjusted, sim.truth)) {
      errors[e.name].push_back(e.estimate - e.truth);
      sigmas[e.name].push_back(e.sigma);
    }
    sigma0_squared.push_back(adjusted.summary.sigma0 * adjusted.summary.sigma0);
    redundancy = static_cast<double>(adjusted.summary.redundancy);
  }
  // boresight 3, lever arm 3, heading rate 1.
  REQUIRE(errors.size() == 7);
  for (const auto& [name, e] : errors) {
    REQUIRE(e.size() == static_cast<std::size_t>(kN));
    double mean = 0, mean_sigma = 0;
    for (double x : e) mean += x / kN;
    for (double s : sigmas[name]) mean_sigma += s / kN;
    double ss = 0;
    for (double x : e) ss += (x - mean) * (x - mean);
    const double sd = std::sqrt(ss / (kN - 1));
    INFO(name << ": empirical sd " << sd << " mean sigma " << mean_sigma << " ratio "
              << sd / mean_sigma << " mean error " << mean);
    CHECK(std::abs(sd / mean_sigma - 1) < tolerance);
  }
  // sigma0^2 is chi-square(r)/r with spread sqrt(2/r); its mean over N blocks
  // has the spread sqrt(2/r)/sqrt(N).
  double mean_s2 = 0;
  for (double s : sigma0_squared) mean_s2 += s / kN;
  const double spread = std::sqrt(2 / redundancy) / std::sqrt(static_cast<double>(kN));
  INFO("mean sigma0^2 " << mean_s2 << " redundancy " << redundancy << " spread " << spread);
  CHECK(std::abs(mean_s2 - 1) < 3 * spread);
}

// Blunders of 1.5 MDB in one image, one GPS and one IMU component, the MDBs
// from a clean adjustment of the same block. Their expected w is 1.5 delta0
// = 6.2 against the critical 3.29, so snooping must reject all three.
TEST_CASE("reliability: data snooping rejects blunders of 1.5 MDB", "[system][reliability]") {
  SimulatedBlock sim = simulate(small_spec(7));
  free_auxiliaries(sim.block);
  const models::AdjustmentResult clean = models::adjust_block(sim.block, adjust_options());
  INFO(clean.summary.message);
  REQUIRE(clean.summary.converged());

  // The observation of each kind with the largest redundancy number in its
  // first component (an image ray of a well-intersected point).
  auto best = [&](ObservationKind kind) {
    const models::ObservationResult* out = nullptr;
    for (const auto& o : clean.observations)
      if (o.kind == kind && !o.mdb.empty() && (!out || o.redundancy[0] > out->redundancy[0]))
        out = &o;
    return out;
  };
  const models::ObservationResult* image = best(ObservationKind::image);
  const models::ObservationResult* gps = best(ObservationKind::gps);
  const models::ObservationResult* imu = best(ObservationKind::imu);
  REQUIRE(image);
  REQUIRE(gps);
  REQUIRE(imu);
  INFO("mdb image " << image->mdb[0] << " m, gps " << gps->mdb[0] << " m, imu " << imu->mdb[0]
                    << " rad");
  Block blundered = sim.block;
  blundered.images[image->index].xy_m.x() += 1.5 * image->mdb[0];
  blundered.gps[gps->index].position_m.x() += 1.5 * gps->mdb[0];
  blundered.imu[imu->index].rph_rad.x() += 1.5 * imu->mdb[0];
  blundered.adjust.snooping = true;
  const models::AdjustmentResult result = models::adjust_block(blundered, adjust_options());
  INFO(result.summary.message);
  REQUIRE(result.summary.converged());

  bool image_rejected = false, gps_rejected = false, imu_rejected = false;
  int others = 0;
  std::ostringstream log;
  for (const auto& r : result.rejections) {
    log << "round " << r.round << " kind " << static_cast<int>(r.kind) << " index " << r.index
        << " w " << r.w << "\n";
    if (r.kind == ObservationKind::image && r.index == image->index)
      image_rejected = true;
    else if (r.kind == ObservationKind::gps && r.index == gps->index)
      gps_rejected = true;
    else if (r.kind == ObservationKind::imu && r.index == imu->index)
      imu_rejected = true;
    else
      ++others;
  }
  // Without blunders each of the n components passes its w-test with
  // probability 1 - alpha0: the false rejections are binomial with mean
  // alpha0 n and (nearly Poisson) spread sqrt(alpha0 n); allow 3 of it.
  const double n = static_cast<double>(residual_components(clean));
  const double expected = result.settings.alpha0 * n;
  INFO(log.str() << "components " << n << " expected false rejections " << expected);
  CHECK(image_rejected);
  CHECK(gps_rejected);
  CHECK(imu_rejected);
  CHECK(others <= expected + 3 * std::sqrt(expected));
}

// GPS given with half its true sigma: its variance factor must come out 4
// times the variance of the GPS noise this simulation drew (in units of its
// true sigma; the same block simulated without noise gives the noise
// itself). The Foerstner estimate factor * vtpv_g / r_g is chi-square(r_g)/r_g
// times the true factor, so its spread is about 4 sqrt(2/r_g); allow 3 of it.
// The block has 6 strips of 20 photos so that r_g is large enough (about 220)
// for "near 4" to mean something: 3 spreads are then about 1.2. The groups
// given with their true sigmas must come out near 1 in the same way.
TEST_CASE("reliability: variance components recover a GPS sigma mis-scaled by 2",
          "[system][reliability]") {
  SimulationSpec spec = small_spec(11);
  spec.flights.front().strips = 6;
  spec.flights.front().photos_per_strip = 20;
  SimulatedBlock sim = simulate(spec);
  spec.add_noise = false;
  const SimulatedBlock noise_free = simulate(spec);
  double noise_square_sum = 0;
  for (std::size_t i = 0; i < sim.block.gps.size(); ++i)
    noise_square_sum +=
        (sim.block.gps[i].position_m - noise_free.block.gps[i].position_m).squaredNorm();
  const double drawn_variance_ratio =
      noise_square_sum / (3.0 * sim.block.gps.size() * std::pow(spec.gps_sigma_m, 2));
  free_auxiliaries(sim.block);
  sim.block.sigmas.gps_m /= 2;
  for (auto& g : sim.block.gps) REQUIRE(g.sigma_m.x() < 0);  // the group default applies
  sim.block.adjust.vce = true;
  const models::AdjustmentResult result = models::adjust_block(sim.block, adjust_options());
  INFO(result.summary.message);
  REQUIRE(result.summary.converged());
  const models::GroupResult* gps = nullptr;
  std::ostringstream log;
  for (const auto& g : result.groups) {
    log << g.name << ": count " << g.count << " r " << g.redundancy << " factor "
        << g.variance_factor << " estimated " << g.estimated_factor << "\n";
    if (g.name == "gps") gps = &g;
  }
  INFO(log.str());
  REQUIRE(gps);
  REQUIRE(gps->redundancy > 100);
  const double spread = 4 * std::sqrt(2 / gps->redundancy);
  INFO("drawn GPS noise variance / sigma^2: " << drawn_variance_ratio);
  CHECK(std::abs(gps->variance_factor - 4 * drawn_variance_ratio) < 3 * spread);
  CHECK(std::abs(gps->estimated_factor - 4 * drawn_variance_ratio) < 3 * spread);
  for (const auto& g : result.groups) {
    if (&g == gps || g.redundancy < 10) continue;
    INFO(g.name);
    CHECK(std::abs(g.variance_factor - 1) < 3 * std::sqrt(2 / g.redundancy));
  }
}

namespace {

// UTM block of 5 strips with a heading rate free per strip.
SimulationSpec drift_spec(const std::vector<double>& heading_rates) {
  SimulationSpec spec;
  spec.seed = 3;
  spec.frame.kind = FrameKind::utm;
  spec.frame.utm_zone = 31;
  spec.flights.front().strips = 5;
  spec.flights.front().photos_per_strip = 8;
  spec.boresight_rad = {3 * kArcmin, -1 * kArcmin, 2 * kArcmin};
  spec.imu_drift_scope = DriftScope::strip;
  spec.imu_rate_rad_s.clear();
  for (double h : heading_rates) spec.imu_rate_rad_s.push_back({0, 0, h});
  return spec;
}

// Names of the strips whose heading rate the t-test (F(1, r)) flags.
std::vector<std::string> flagged_strips(const SimulatedBlock& sim, std::ostringstream& log) {
  Block block = sim.block;
  block.estimates.push_back({"mount.m1.boresight", std::nullopt, {}});
  block.imu_drift.rate = true;
  block.imu_drift.angles = {false, false, true};
  const models::AdjustmentResult result = models::adjust_block(block, adjust_options());
  log << result.summary.message << "\n";
  REQUIRE(result.summary.converged());
  const double sigma0 = result.summary.sigma0;
  const double r = static_cast<double>(result.summary.redundancy);
  std::vector<std::string> out;
  for (const auto& strip : sim.block.strips) {
    const std::string name = "imu_drift." + strip.id + ".rate.heading";
    const auto p = std::find_if(result.parameters.begin(), result.parameters.end(),
                                [&](const models::ParameterResult& q) { return q.name == name; });
    REQUIRE(p != result.parameters.end());
    REQUIRE(p->sigma > 0);
    const double q = (p->sigma / sigma0) * (p->sigma / sigma0);
    const lsq::HypothesisTest t =
        lsq::f_test(Eigen::MatrixXd::Identity(1, 1), Eigen::VectorXd::Zero(1),
                    Eigen::VectorXd::Constant(1, p->value), Eigen::MatrixXd::Constant(1, 1, q),
                    sigma0, r, result.settings.alpha);
    log << name << ": value " << p->value << " sigma " << p->sigma << " F " << t.statistic
        << " critical " << t.critical << (t.rejected ? " FLAGGED" : "") << "\n";
    if (t.rejected) out.push_back(strip.id);
  }
  return out;
}

}  // namespace

TEST_CASE("reliability: the per-strip heading drift test flags exactly the drifting strips",
          "[system][reliability]") {
  // 2e-5 rad/s: 0.5 mrad at the ends of a 50 s strip, many sigmas of the rate.
  const std::vector<double> rates{0, 2e-5, 0, -2e-5, 0};
  const SimulatedBlock sim = simulate(drift_spec(rates));
  REQUIRE(sim.block.strips.size() == rates.size());
  std::vector<std::string> expected;
  for (std::size_t s = 0; s < rates.size(); ++s)
    if (rates[s] != 0) expected.push_back(sim.block.strips[s].id);
  std::ostringstream log;
  const std::vector<std::string> flagged = flagged_strips(sim, log);
  INFO(log.str());
  CHECK(flagged == expected);
}

TEST_CASE("reliability: without drift the per-strip heading test flags at most what alpha allows",
          "[system][reliability]") {
  const std::vector<double> rates(5, 0.0);
  const SimulatedBlock sim = simulate(drift_spec(rates));
  std::ostringstream log;
  const std::vector<std::string> flagged = flagged_strips(sim, log);
  // Each of the 5 tests flags a drift-free strip with probability alpha:
  // binomial, mean alpha n, spread sqrt(alpha n); allow 3 of it.
  const double mean = 0.001 * static_cast<double>(rates.size());
  INFO(log.str() << "allowed " << mean + 3 * std::sqrt(mean));
  CHECK(static_cast<double>(flagged.size()) <= mean + 3 * std::sqrt(mean));
}
