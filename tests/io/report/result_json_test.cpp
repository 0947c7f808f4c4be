// Tests of models/pipeline/adjust_block, io/report/result_json, io/report/residuals_csv and
// io/project/project_writer on a small simulated block: the result converges, its
// JSON has the keys of docs/results.md with consistent values, the
// residual file has one line per component, and a written project parses
// back to a block that adjusts to the same sigma0, also with GPS records
// that leave coordinates unobserved (`-`), whose residuals, redundancy and
// outputs hold only the observed components; with robust reweighting every
// residual line carries the weight of its observation, and the robust
// section names the residual components of every down-weighted one.
#include "alidade/io/report/result_json.hpp"
#include "alidade/io/project/project_parser.hpp"
#include "alidade/io/project/project_writer.hpp"
#include "alidade/io/report/report_text.hpp"
#include "alidade/io/report/residuals_csv.hpp"
#include "alidade/models/pipeline/adjust_block.hpp"
#include "alidade/models/simulation/simulator.hpp"
#include "system/planted_blunders.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

using namespace alidade;

namespace {

models::SimulatedBlock small_block() {
  models::SimulationSpec spec;
  spec.flights.front().strips = 2;
  spec.flights.front().photos_per_strip = 5;
  spec.boresight_rad = {2e-4, -1e-4, 3e-4};
  spec.check_points = 3;
  models::SimulatedBlock simulated = models::simulate(spec);
  simulated.block.estimates.push_back({"mount.m1.boresight", std::nullopt, {}});
  return simulated;
}

// The small block with the GPS of photos 0..3 height only and of photos 4, 5
// planimetric with their own sigmas (`-` for Z).
models::SimulatedBlock partial_gps_block() {
  models::SimulatedBlock simulated = small_block();
  for (int i = 0; i < 4; ++i) simulated.block.gps[i].observed = {false, false, true};
  for (int i = 4; i < 6; ++i) {
    simulated.block.gps[i].observed = {true, true, false};
    simulated.block.gps[i].sigma_m = {0.04, 0.04, -1};
  }
  return simulated;
}

models::AdjustOptions options() {
  models::AdjustOptions o;
  o.project = "small.adj";
  o.threads = 1;
  return o;
}

// The robust test block with its planted blunders, adjusted with Danish
// reweighting.
struct RobustRun {
  std::vector<testing::Blunder> blunders;
  models::AdjustmentResult result;
};

RobustRun danish_run() {
  models::Block block = testing::robust_test_block().block;
  RobustRun run;
  run.blunders = testing::plant_blunders(block);
  block.adjust.robust = models::Robust::danish;
  run.result = models::adjust_block(block, options());
  return run;
}

}  // namespace

TEST_CASE("result.json of an adjusted block has the keys and values of docs/results.md",
          "[io][result_json]") {
  const models::SimulatedBlock simulated = small_block();
  int iterations_seen = 0;
  models::AdjustOptions o = options();
  o.on_iteration = [&](const lsq::IterationInfo&) { ++iterations_seen; };
  const models::AdjustmentResult result = models::adjust_block(simulated.block, o);
  REQUIRE(result.summary.converged());
  CHECK(iterations_seen == result.summary.iterations);

  const nlohmann::ordered_json json = io::result_json(result);
  for (const char* key :
       {"format", "converged", "iterations", "sigma0", "redundancy", "global_test", "groups",
        "parameters", "correlations", "observations", "checkpoints"})
    CHECK(json.contains(key));
  CHECK(json["format"] == "alidade-result/1");
  CHECK(json["converged"] == true);
  CHECK(json["redundancy"].get<std::int64_t>() > 0);
  const double sigma0 = json["sigma0"].get<double>();
  CHECK(sigma0 > 0.7);
  CHECK(sigma0 < 1.3);
  for (const char* key : {"statistic", "lower", "upper", "passed"})
    CHECK(json["global_test"].contains(key));
  CHECK(json["global_test"]["statistic"].get<double>() == Approx(sigma0 * sigma0));

  // The boresight is free, estimated within 4 sigma of its truth.
  int boresight_components = 0;
  for (const auto& parameter : json["parameters"]) {
    const std::string name = parameter["name"];
    if (name.rfind("mount.m1.boresight.", 0) != 0) continue;
    ++boresight_components;
    CHECK(parameter["state"] == "free");
    const double sigma = parameter["sigma"];
    REQUIRE(sigma > 0);
    const std::string axis_name = name.substr(name.rfind('.') + 1);
    const int axis = axis_name == "omega" ? 0 : axis_name == "phi" ? 1 : 2;
    CHECK(std::abs(parameter["value"].get<double>() - simulated.truth.boresight_rad[axis]) <
          4 * sigma);
  }
  CHECK(boresight_components == 3);

  // The one free auxiliary block, the boresight, is significant (truth 20-60 arcsec off zero).
  REQUIRE(json["tests"].size() == 1);
  CHECK(json["tests"][0]["parameters"].size() == 3);
  CHECK(json["tests"][0]["rejected"] == true);

  // Sum of the redundancy numbers of all components is the redundancy.
  double redundancy = 0;
  std::size_t components = 0;
  for (const auto& observation : json["observations"]) {
    for (const char* key :
         {"kind", "photo", "point", "residual", "redundancy", "w", "mdb", "rejected"})
      REQUIRE(observation.contains(key));
    CHECK(observation["residual"].size() == observation["w"].size());
    for (const auto& r : observation["redundancy"]) redundancy += r.get<double>();
    components += observation["residual"].size();
  }
  CHECK(redundancy == Approx(json["redundancy"].get<double>()).epsilon(1e-6));

  std::int64_t group_count = 0;
  for (const auto& group : json["groups"]) {
    for (const char* key : {"name", "count", "redundancy", "variance_factor"})
      CHECK(group.contains(key));
    group_count += group["count"].get<std::int64_t>();
  }
  CHECK(group_count == static_cast<std::int64_t>(components));

  REQUIRE(json["checkpoints"].size() == 3);
  for (const auto& checkpoint : json["checkpoints"]) {
    REQUIRE(checkpoint["difference"].size() == 3);
    for (const auto& d : checkpoint["difference"]) CHECK(std::abs(d.get<double>()) < 0.5);
  }

  std::ostringstream csv;
  io::write_residuals_csv(result, csv);
  const std::string text = csv.str();
  CHECK(text.rfind("kind,photo,point,component,residual,sigma,redundancy,w,mdb,rejected,weight\n",
                   0) == 0);
  CHECK(static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) == components + 1);
}

TEST_CASE("residuals.csv gives every component the robust weight of its observation",
          "[io][residuals_csv]") {
  const RobustRun run = danish_run();
  const models::AdjustmentResult& result = run.result;
  const std::vector<testing::Blunder>& blunders = run.blunders;
  INFO(result.summary.message);
  REQUIRE(result.summary.converged());
  REQUIRE(result.robust.weights_in_final);
  for (const testing::Blunder& b : blunders) CHECK(testing::observation_of(result, b).weight < 1);

  std::ostringstream csv;
  io::write_residuals_csv(result, csv);
  std::istringstream lines(csv.str());
  std::string line;
  std::getline(lines, line);
  CHECK(line == "kind,photo,point,component,residual,sigma,redundancy,w,mdb,rejected,weight");
  // The lines follow the observations, one per component; the weight is the
  // last field, written with 6 significant digits (relative rounding error
  // at most 5e-6, so 1e-5 is the tolerance).
  for (const models::ObservationResult& observation : result.observations)
    for (std::size_t c = 0; c < observation.residual.size(); ++c) {
      REQUIRE(std::getline(lines, line));
      INFO(line);
      const std::string prefix = std::string(models::observation_kind_name(observation.kind)) +
                                 "," + observation.photo + "," + observation.point + ",";
      REQUIRE(line.rfind(prefix, 0) == 0);
      CHECK(std::stod(line.substr(line.rfind(',') + 1)) ==
            Approx(observation.weight).epsilon(1e-5));
    }
  CHECK_FALSE(std::getline(lines, line));
}

TEST_CASE("the robust section names the components of each down-weighted observation",
          "[io][result_json][report]") {
  const RobustRun run = danish_run();
  const models::AdjustmentResult& result = run.result;
  REQUIRE(result.summary.converged());
  REQUIRE(result.robust.downweighted.size() >= run.blunders.size());
  const nlohmann::ordered_json json = io::result_json(result);
  const auto& listed = json["robust"]["downweighted"];
  REQUIRE(listed.size() == result.robust.downweighted.size());
  for (std::size_t k = 0; k < listed.size(); ++k) {
    const models::RobustObservation& o = result.robust.downweighted[k];
    // The same rows as the observation's entry in "observations".
    const auto entry =
        std::find_if(result.observations.begin(), result.observations.end(), [&](const auto& r) {
          return r.kind == o.kind && r.photo == o.photo && r.point == o.point;
        });
    REQUIRE(entry != result.observations.end());
    CHECK(o.components == entry->components);
    REQUIRE(o.components.size() == o.residual.size());
    CHECK(listed[k]["components"] ==
          json["observations"][entry - result.observations.begin()]["components"]);
  }
  std::ostringstream report;
  io::write_report(result, report);
  const std::string text = report.str();
  const std::string section = text.substr(text.find("Robust reweighting"));
  // The GPS blunders are along X, the IMU ones in roll; each row is named.
  CHECK_THAT(section, Catch::Contains(" X=") && Catch::Contains(" Z=") &&
                          Catch::Contains(" roll=") && Catch::Contains(" heading=") &&
                          Catch::Contains(" x=") && Catch::Contains(" y="));
}

TEST_CASE("a written project parses back and adjusts to the same sigma0", "[io][project_writer]") {
  const models::SimulatedBlock simulated = small_block();
  std::ostringstream project;
  io::write_project(simulated.block, project);
  const models::Block parsed = io::parse_project_text(project.str(), "written.adj");
  REQUIRE(parsed.photos.size() == simulated.block.photos.size());
  REQUIRE(parsed.images.size() == simulated.block.images.size());
  CHECK(parsed.images.back().xy_m == simulated.block.images.back().xy_m);
  CHECK(parsed.gps.front().position_m == simulated.block.gps.front().position_m);
  const models::AdjustmentResult direct = models::adjust_block(simulated.block, options());
  const models::AdjustmentResult read_back = models::adjust_block(parsed, options());
  REQUIRE(read_back.summary.converged());
  CHECK(read_back.summary.sigma0 == Approx(direct.summary.sigma0).epsilon(1e-9));
  CHECK(read_back.summary.redundancy == direct.summary.redundancy);
}

TEST_CASE("a robust constant round-trips through the writer", "[io][project_writer]") {
  models::Block block = small_block().block;
  block.adjust.robust = models::Robust::danish;
  block.adjust.robust_constant = 2.25;
  std::ostringstream project;
  io::write_project(block, project);
  CHECK_THAT(project.str(), Catch::Contains(" robust=danish:2.25\n"));
  const models::Block parsed = io::parse_project_text(project.str(), "written.adj");
  CHECK(parsed.adjust.robust == models::Robust::danish);
  REQUIRE(parsed.adjust.robust_constant);
  CHECK(*parsed.adjust.robust_constant == 2.25);
  std::ostringstream again;
  io::write_project(parsed, again);
  CHECK(again.str() == project.str());

  // Without a constant, the plain name (the default k or c).
  block.adjust.robust = models::Robust::huber;
  block.adjust.robust_constant.reset();
  std::ostringstream plain;
  io::write_project(block, plain);
  CHECK_THAT(plain.str(), Catch::Contains(" robust=huber\n"));
  CHECK_FALSE(io::parse_project_text(plain.str(), "written.adj").adjust.robust_constant);
}

TEST_CASE("gps with unobserved coordinates round-trips through the writer",
          "[io][project_writer]") {
  const models::Block block = partial_gps_block().block;
  std::ostringstream project;
  io::write_project(block, project);
  CHECK_THAT(project.str(), Catch::Contains("gps " + block.photos[0].id + " - - "));
  CHECK_THAT(project.str(), Catch::Contains(" sigma=0.04,0.04,-\n"));
  const models::Block parsed = io::parse_project_text(project.str(), "written.adj");
  REQUIRE(parsed.gps.size() == block.gps.size());
  for (std::size_t i = 0; i < block.gps.size(); ++i) {
    INFO("gps " << i);
    CHECK(parsed.gps[i].observed == block.gps[i].observed);
    for (int c = 0; c < 3; ++c)
      if (block.gps[i].observed[c]) {
        CHECK(parsed.gps[i].position_m[c] == block.gps[i].position_m[c]);
        CHECK(parsed.gps[i].sigma_m[c] == block.gps[i].sigma_m[c]);
      }
  }
  std::ostringstream again;
  io::write_project(parsed, again);
  CHECK(again.str() == project.str());
}

TEST_CASE("height-only and planimetric GPS: only the observed components count",
          "[io][adjust_block]") {
  const models::SimulatedBlock simulated = small_block();
  const models::SimulatedBlock partial = partial_gps_block();
  const models::AdjustmentResult full = models::adjust_block(simulated.block, options());
  const models::AdjustmentResult result = models::adjust_block(partial.block, options());
  INFO(result.summary.message);
  REQUIRE(full.summary.converged());
  REQUIRE(result.summary.converged());
  // The same unknowns; 4 height-only GPS lose 2 components each, 2
  // planimetric ones 1 each.
  const std::int64_t dropped = 4 * 2 + 2 * 1;
  CHECK(result.summary.redundancy == full.summary.redundancy - dropped);
  CHECK(result.summary.observations == full.summary.observations - dropped);
  const auto gps_group = std::find_if(result.groups.begin(), result.groups.end(),
                                      [](const models::GroupResult& g) { return g.name == "gps"; });
  REQUIRE(gps_group != result.groups.end());
  CHECK(gps_group->count == static_cast<std::int64_t>(3 * partial.block.gps.size()) - dropped);
  REQUIRE(gps_group->rms.size() == 3);
  for (const double rms : gps_group->rms) CHECK(std::isfinite(rms));

  const auto gps_observation = [&](int index) {
    const auto found =
        std::find_if(result.observations.begin(), result.observations.end(),
                     [&](const models::ObservationResult& o) {
                       return o.kind == models::ObservationKind::gps && o.index == index;
                     });
    REQUIRE(found != result.observations.end());
    return *found;
  };
  const models::ObservationResult height = gps_observation(0);
  CHECK(height.components == std::vector<int>{2});
  REQUIRE(height.residual.size() == 1);
  // The redundancy number of a height-only GPS observation is a share of
  // one component: within (0, 1].
  CHECK(height.redundancy[0] > 0);
  CHECK(height.redundancy[0] <= 1);
  CHECK(gps_observation(4).components == std::vector<int>{0, 1});
  CHECK(gps_observation(9).components == std::vector<int>{0, 1, 2});

  const nlohmann::ordered_json json = io::result_json(result);
  bool found_height = false;
  for (const auto& o : json["observations"])
    if (o["kind"] == "gps" && o["photo"] == partial.block.photos[0].id) {
      CHECK(o["components"] == nlohmann::ordered_json::array({"Z"}));
      CHECK(o["residual"].size() == 1);
      found_height = true;
    }
  CHECK(found_height);
  std::ostringstream csv;
  io::write_residuals_csv(result, csv);
  const std::string prefix = "gps," + partial.block.photos[0].id + ",,";
  CHECK_THAT(csv.str(), Catch::Contains(prefix + "Z,"));
  CHECK_THAT(csv.str(), !Catch::Contains(prefix + "X,"));
}

TEST_CASE("data snooping rejects a gross GPS error", "[io][adjust_block]") {
  models::SimulatedBlock simulated = small_block();
  simulated.block.adjust.snooping = true;
  simulated.block.gps[4].position_m.z() += 1.0;  // 20 sigma
  const models::AdjustmentResult result = models::adjust_block(simulated.block, options());
  INFO(result.summary.message);
  REQUIRE(result.summary.converged());
  REQUIRE_FALSE(result.rejections.empty());
  CHECK(result.rejections.front().kind == models::ObservationKind::gps);
  CHECK(result.rejections.front().index == 4);
  CHECK(std::abs(result.rejections.front().w) > result.settings.w_critical());
}
