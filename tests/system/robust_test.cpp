// Robust reweighting on a simulated block with planted gross errors of 10 to
// 30 sigma in image, GPS and IMU observations: the Danish method gives the
// blunders weights near 0 and the clean observations weight 1, and brings
// the auxiliary parameters back to the truth where the plain adjustment is
// pulled off; Huber's weights reduce the pull; result.json and report.txt
// list every down-weighted observation; with snooping=on the located
// blunders are rejected and the final adjustment is unweighted; danish:C
// computes the weights with that c.
#include "alidade/io/report/report_text.hpp"
#include "alidade/io/report/result_json.hpp"
#include "alidade/lsq/robust_weights.hpp"
#include "alidade/models/pipeline/adjust_block.hpp"
#include "system/planted_blunders.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

using namespace alidade;
using namespace alidade::models;
using namespace alidade::testing;

namespace {

models::AdjustOptions adjust_options() {
  models::AdjustOptions o;
  o.project = "robust.adj";
  o.threads = 2;
  return o;
}

models::AdjustmentResult adjusted(Block block, Robust robust, bool snooping = false,
                                  std::optional<double> constant = std::nullopt) {
  block.adjust.robust = robust;
  block.adjust.robust_constant = constant;
  block.adjust.snooping = snooping;
  models::AdjustmentResult result = models::adjust_block(std::move(block), adjust_options());
  INFO(result.summary.message);
  REQUIRE(result.summary.converged());
  return result;
}

bool is_blunder(const models::ObservationResult& o, const std::vector<Blunder>& blunders) {
  return std::any_of(blunders.begin(), blunders.end(),
                     [&](const Blunder& b) { return b.kind == o.kind && b.index == o.index; });
}

// Truth of the free auxiliary components.
std::map<std::string, double> auxiliary_truth(const SimulationTruth& truth) {
  return {{"mount.m1.lever.x", truth.lever_m_camera.x()},
          {"mount.m1.lever.y", truth.lever_m_camera.y()},
          {"mount.m1.lever.z", truth.lever_m_camera.z()},
          {"mount.m1.boresight.omega", truth.boresight_rad.x()},
          {"mount.m1.boresight.phi", truth.boresight_rad.y()},
          {"mount.m1.boresight.kappa", truth.boresight_rad.z()},
          {"imu_drift.block.rate.heading", truth.imu_rate_rad_s.front().z()}};
}

// (estimate - truth) / sigma of every free auxiliary component, sigma from
// the adjustment of the clean block: one yardstick for all variants (the
// plain adjustment's own sigmas are inflated by its blunders).
std::map<std::string, double> normalised_errors(const models::AdjustmentResult& result,
                                                const models::AdjustmentResult& clean,
                                                const SimulationTruth& truth) {
  const auto expected = auxiliary_truth(truth);
  std::map<std::string, double> out;
  for (const auto& [name, value] : expected) {
    const auto find = [&](const models::AdjustmentResult& r) {
      const auto it =
          std::find_if(r.parameters.begin(), r.parameters.end(),
                       [&](const models::ParameterResult& p) { return p.name == name; });
      REQUIRE(it != r.parameters.end());
      return *it;
    };
    const models::ParameterResult estimate = find(result);
    const models::ParameterResult yardstick = find(clean);
    REQUIRE(yardstick.sigma > 0);
    out[name] = (estimate.value - value) / yardstick.sigma;
  }
  return out;
}

double largest_abs(const std::map<std::string, double>& errors) {
  double out = 0;
  for (const auto& [name, e] : errors) out = std::max(out, std::abs(e));
  return out;
}

std::string describe(const std::map<std::string, double>& errors) {
  std::ostringstream out;
  for (const auto& [name, e] : errors) out << "  " << name << " " << e << "\n";
  return out.str();
}

struct Runs {
  SimulatedBlock sim = robust_test_block();
  Block blundered = sim.block;
  std::vector<Blunder> blunders = plant_blunders(blundered);
  models::AdjustmentResult clean = adjusted(sim.block, Robust::off);
};

}  // namespace

TEST_CASE("robust: the Danish method down-weights planted blunders and recovers the truth",
          "[system][robust]") {
  const Runs runs;
  const models::AdjustmentResult plain = adjusted(runs.blundered, Robust::off);
  const models::AdjustmentResult danish = adjusted(runs.blundered, Robust::danish);
  const auto e_clean = normalised_errors(runs.clean, runs.clean, runs.sim.truth);
  const auto e_plain = normalised_errors(plain, runs.clean, runs.sim.truth);
  const auto e_danish = normalised_errors(danish, runs.clean, runs.sim.truth);
  std::ostringstream log;
  log << "clean (sigma0 " << runs.clean.summary.sigma0 << "):\n"
      << describe(e_clean) << "plain (sigma0 " << plain.summary.sigma0 << "):\n"
      << describe(e_plain) << "danish (sigma0 " << danish.summary.sigma0 << ", "
      << danish.robust.rounds << " rounds, settled " << danish.robust.settled << "):\n"
      << describe(e_danish);
  for (const Blunder& b : runs.blunders)
    log << "blunder " << observation_kind_name(b.kind) << " " << b.index << " (" << b.sigmas
        << " sigma): weight " << observation_of(danish, b).weight << "\n";
  INFO(log.str());

  CHECK(danish.robust.settled);
  CHECK(danish.robust.weights_in_final);
  // A blunder of >= 10 sigma ends with t near its size (r -> 1 once it is
  // down-weighted), so w = exp(1 - (10/3)^2) = 4e-5 or less; 1e-3 leaves room
  // for a t down to 8.
  for (const Blunder& b : runs.blunders) CHECK(observation_of(danish, b).weight < 1e-3);
  // Clean observations: t is |N(0,1)| (largest of 2 or 3 components), above
  // c = 3 with probability 0.5-0.8 %, so about 1 in 100 is down-weighted;
  // allow 2 %. None is far out: t > 5 (w < 0.17) has probability ~1e-6.
  int clean = 0, downweighted = 0;
  double lowest = 1;
  for (const auto& o : danish.observations) {
    if (is_blunder(o, runs.blunders)) continue;
    ++clean;
    if (o.weight < 1) ++downweighted;
    lowest = std::min(lowest, o.weight);
  }
  INFO("clean observations " << clean << ", down-weighted " << downweighted << ", lowest weight "
                             << lowest);
  CHECK(downweighted <= 0.02 * clean);
  CHECK(lowest > 0.17);
  // The estimates: a normalised error is N(0,1) for an unbiased estimate;
  // 4 sigma is the limit of the calibration block tests. The plain
  // adjustment must be visibly pulled (beyond 5 sigma somewhere: the 20-sigma
  // GPS blunder alone moves lever.x by about 20 sigma_gps / 6 against its
  // sigma of about sigma_gps / sqrt(12)).
  CHECK(largest_abs(e_danish) < 4);
  CHECK(largest_abs(e_plain) > 5);
  // The Danish estimates also lie within 1 sigma of the clean adjustment's:
  // weights near 0 remove 2 of the 12 GPS and 2 of the 12 IMU epochs, which
  // moves the parameters they determine by a difference of sigma about
  // sqrt(12/10 - 1) = 0.45 clean sigmas; 1 allows 2.2 of it.
  for (const auto& [name, e] : e_danish) CHECK(std::abs(e - e_clean.at(name)) < 1);
}

TEST_CASE("robust: Huber weights reduce the pull of the blunders", "[system][robust]") {
  const Runs runs;
  const models::AdjustmentResult plain = adjusted(runs.blundered, Robust::off);
  const models::AdjustmentResult huber = adjusted(runs.blundered, Robust::huber);
  const auto e_plain = normalised_errors(plain, runs.clean, runs.sim.truth);
  const auto e_huber = normalised_errors(huber, runs.clean, runs.sim.truth);
  std::ostringstream log;
  log << "plain:\n"
      << describe(e_plain) << "huber (" << huber.robust.rounds << " rounds, settled "
      << huber.robust.settled << "):\n"
      << describe(e_huber);
  for (const Blunder& b : runs.blunders)
    log << "blunder " << observation_kind_name(b.kind) << " " << b.index << " (" << b.sigmas
        << " sigma): weight " << observation_of(huber, b).weight << "\n";
  INFO(log.str());
  CHECK(huber.robust.settled);
  // Huber's weight k / t: a blunder of >= 10 sigma keeps most of its size in
  // t, so its weight is below k / 5 = 0.3.
  for (const Blunder& b : runs.blunders) CHECK(observation_of(huber, b).weight < 0.3);
  // Bounded influence: the largest error at most half the plain one.
  CHECK(largest_abs(e_huber) < 0.5 * largest_abs(e_plain));
}

TEST_CASE("robust: result.json and report.txt list every down-weighted observation",
          "[system][robust]") {
  const Runs runs;
  const models::AdjustmentResult danish = adjusted(runs.blundered, Robust::danish);
  const nlohmann::ordered_json json = io::result_json(danish);
  REQUIRE(json.contains("robust"));
  const auto& robust = json["robust"];
  CHECK(robust["function"] == "danish");
  CHECK(robust["constant"].get<double>() == 3.0);
  CHECK(robust["weights_in_final"] == true);
  CHECK(robust["rounds"].get<int>() == danish.robust.rounds);
  // Every observation with weight < 1 in "observations" is in "downweighted".
  std::size_t below_one = 0;
  for (const auto& o : json["observations"]) {
    REQUIRE(o.contains("weight"));
    if (o["weight"].get<double>() < 1) ++below_one;
  }
  CHECK(robust["downweighted"].size() == below_one);
  CHECK(below_one >= runs.blunders.size());
  std::ostringstream report;
  io::write_report(danish, report);
  const std::string text = report.str();
  CHECK(text.find("Robust reweighting\n") != std::string::npos);
  for (const Blunder& b : runs.blunders) {
    const models::ObservationResult& o = observation_of(danish, b);
    const auto entry = std::find_if(robust["downweighted"].begin(), robust["downweighted"].end(),
                                    [&](const auto& d) {
                                      return d["kind"] == observation_kind_name(b.kind) &&
                                             d["photo"] == o.photo && d["point"] == o.point;
                                    });
    REQUIRE(entry != robust["downweighted"].end());
    CHECK((*entry)["weight"].get<double>() == o.weight);
    CHECK((*entry)["test"].get<double>() > 8);
    CHECK((*entry)["rejected"] == false);
    // The report line: kind, index, photo and point, then t and the weight
    // (below 1e-3, so written with an exponent).
    const std::string photo = o.photo.empty() ? "-" : o.photo;
    bool listed = false;
    std::istringstream lines(text);
    for (std::string l; std::getline(lines, l);)
      if (l.rfind(observation_kind_name(b.kind), 0) == 0 &&
          l.find(std::string(" ").append(std::to_string(b.index)).append(" ")) !=
              std::string::npos &&
          l.find(std::string(" ").append(photo).append(" ")) != std::string::npos &&
          l.find("e-") != std::string::npos)
        listed = true;
    CHECK(listed);
  }
}

TEST_CASE(
    "robust with snooping: the located blunders are rejected, the final adjustment unweighted",
    "[system][robust]") {
  const Runs runs;
  const models::AdjustmentResult result = adjusted(runs.blundered, Robust::danish, true);
  CHECK_FALSE(result.robust.weights_in_final);
  for (const auto& o : result.observations) CHECK(o.weight == 1);
  for (const Blunder& b : runs.blunders) {
    const models::ObservationResult& o = observation_of(result, b);
    CHECK(o.rejected);
    const auto rejection = std::find_if(
        result.rejections.begin(), result.rejections.end(),
        [&](const models::Rejection& r) { return r.kind == b.kind && r.index == b.index; });
    REQUIRE(rejection != result.rejections.end());
    CHECK(rejection->round == 0);
    // Tested as a prediction, a rejected blunder of s sigma has w of about
    // s sqrt(r), r its redundancy number when it was in the adjustment:
    // with s >= 10 and r above 0.25 that stays beyond the critical value
    // by more than the noise (1) of w, so the rejection stands.
    double largest = 0;
    for (const double w : o.w) largest = std::max(largest, std::abs(w));
    INFO(observation_kind_name(b.kind) << " " << b.index << " prediction w " << largest);
    CHECK(largest > result.settings.w_critical() + 1);
  }
  const auto errors = normalised_errors(result, runs.clean, runs.sim.truth);
  INFO(describe(errors));
  CHECK(largest_abs(errors) < 4);
  CHECK(result.global_test.passed);
}

// Regression: rejecting both rays of a 2-ray point (or one of them) leaves
// it undetermined and ended the adjustment as rank deficient. A blunder on
// such a point is down-weighted and listed, but never rejected.
TEST_CASE("robust with snooping: a blunder on a 2-ray point is listed, not rejected",
          "[system][robust]") {
  SimulatedBlock sim = robust_test_block();
  Block& block = sim.block;
  std::vector<int> rays(block.points.size(), 0);
  for (const auto& image : block.images) ++rays[image.point];
  const int point = static_cast<int>(std::max_element(rays.begin(), rays.end()) - rays.begin());
  REQUIRE(rays[point] > 2);
  int kept = 0;
  std::erase_if(block.images,
                [&](const ImageObservation& image) { return image.point == point && ++kept > 2; });
  std::vector<int> pair;
  for (int i = 0; i < static_cast<int>(block.images.size()); ++i)
    if (block.images[i].point == point) pair.push_back(i);
  REQUIRE(pair.size() == 2);
  // Across the base (y, in a strip flown along x): an x-parallax would only
  // move the point's height.
  block.images[pair[0]].xy_m.y() += 20 * block.sigmas.image_m.y();

  const models::AdjustmentResult result = adjusted(block, Robust::danish, true);
  for (const int i : pair) {
    const Blunder ray{ObservationKind::image, i, 20};
    CHECK_FALSE(observation_of(result, ray).rejected);
    const auto listed = std::find_if(
        result.robust.downweighted.begin(), result.robust.downweighted.end(),
        [&](const models::RobustObservation& o) { return o.kind == ray.kind && o.index == i; });
    REQUIRE(listed != result.robust.downweighted.end());
    CHECK(listed->test > result.settings.w_critical());
    CHECK_FALSE(listed->rejected);
  }
  // Data snooping alone keeps the pair as well.
  const models::AdjustmentResult snooped = adjusted(block, Robust::off, true);
  for (const int i : pair)
    CHECK_FALSE(observation_of(snooped, {ObservationKind::image, i, 20}).rejected);
}

TEST_CASE("robust: danish:2 reweights with c = 2", "[system][robust]") {
  // The planted blunders and a further 8-sigma GPS blunder (along Y, on the
  // last epoch, which the planted ones leave clean).
  const Runs runs;
  Block block = runs.blundered;
  const int last = static_cast<int>(block.gps.size()) - 1;
  REQUIRE(std::none_of(runs.blunders.begin(), runs.blunders.end(), [&](const Blunder& b) {
    return b.kind == ObservationKind::gps && b.index == last;
  }));
  block.gps[last].position_m.y() += 8 * block.sigmas.gps_m.y();
  const models::AdjustmentResult c3 = adjusted(block, Robust::danish);
  const models::AdjustmentResult c2 = adjusted(block, Robust::danish, false, 2.0);
  CHECK(c3.robust.constant == 3.0);
  CHECK(c2.robust.constant == 2.0);
  CHECK(io::result_json(c2)["robust"]["constant"].get<double>() == 2.0);
  std::ostringstream report;
  io::write_report(c2, report);
  CHECK_THAT(report.str(), Catch::Contains("c = 2;"));

  // Every listed weight is the Danish weight of its t with c = 2. The final
  // weights come from the round before the one that gave t, and the rounds
  // stop once no weight changes by 0.01 or more, so they agree within 0.01.
  REQUIRE(c2.robust.settled);
  lsq::RobustSettings two;
  two.function = lsq::RobustFunction::danish;
  two.danish_c = 2;
  REQUIRE_FALSE(c2.robust.downweighted.empty());
  for (const models::RobustObservation& o : c2.robust.downweighted) {
    INFO(observation_kind_name(o.kind) << " " << o.index << " t " << o.test);
    CHECK(std::abs(o.weight - lsq::robust_weight(o.test, two)) < 0.01);
  }
  // The 8-sigma blunder ends with t of about 6 (its redundancy number stays
  // below 1), between both thresholds and the floor: w = exp(1 - (t/3)^2),
  // 0.05 at t = 6, with c = 3 and exp(1 - (t/2)^2), 3e-4, with c = 2. For
  // every t in (3, 11.6), where the c = 3 weight lies in (1e-6, 1), the
  // c = 2 one is lower.
  const Blunder eight{ObservationKind::gps, last, 8};
  const double w3 = observation_of(c3, eight).weight;
  const double w2 = observation_of(c2, eight).weight;
  INFO("weight with c = 3: " << w3 << ", with c = 2: " << w2);
  CHECK(w3 < 1);
  CHECK(w3 > 1e-6);
  CHECK(w2 < w3);
}
