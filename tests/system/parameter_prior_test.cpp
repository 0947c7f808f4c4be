// A weighted parameter's a priori sigma, from the project through the
// adjustment to the outputs: `estimate mount.m1.boresight
// sigma.mount.m1.boresight=60arcsec` reaches ParameterResult (state
// weighted, prior_sigma 60"), result.json (`prior_sigma`) and report.txt's
// auxiliary parameters (the `prior` column beside the posterior sigma),
// while a free parameter carries no prior.
#include "alidade/io/project/project_parser.hpp"
#include "alidade/io/project/project_writer.hpp"
#include "alidade/io/report/report_text.hpp"
#include "alidade/io/report/result_json.hpp"
#include "alidade/models/pipeline/adjust_block.hpp"
#include "system/simulated_adjustment.hpp"

#include <nlohmann/json.hpp>

#include <catch2/catch.hpp>

#include <numbers>
#include <regex>
#include <sstream>
#include <string>

using namespace alidade;
using json = nlohmann::json;

namespace {

constexpr double kArcsecRad = std::numbers::pi / 648000;

struct Outputs {
  models::AdjustmentResult result;
  std::string report;
  json result_json;
};

// The small simulated block written as a project, its boresight weighted
// by 60" and its lever arm free, adjusted as `alidade adjust` does.
const Outputs& weighted_boresight_outputs() {
  static const Outputs outputs = [] {
    models::Block simulated = models::simulate(testing::small_spec(11)).block;
    simulated.imu_drift.rate = true;
    simulated.imu_drift.angles = {false, false, true};
    std::ostringstream text;
    io::write_project(simulated, text);
    text << "estimate mount.m1.lever\n"
            "estimate mount.m1.boresight sigma.mount.m1.boresight=60arcsec\n";
    models::AdjustOptions options;
    options.threads = 2;
    Outputs out;
    out.result = models::adjust_block(io::parse_project_text(text.str(), "weighted.adj"), options);
    std::ostringstream report, result_json;
    io::write_report(out.result, report);
    io::write_result_json(out.result, result_json);
    out.report = report.str();
    out.result_json = json::parse(result_json.str());
    return out;
  }();
  return outputs;
}

const models::ParameterResult& parameter(const models::AdjustmentResult& r,
                                         const std::string& name) {
  for (const auto& p : r.parameters)
    if (p.name == name) return p;
  FAIL("no parameter " << name);
  throw;
}

std::string report_line(const std::string& report, const std::string& name) {
  const auto at = report.find("\n" + name + " ");
  if (at == std::string::npos) return {};
  return report.substr(at + 1, report.find('\n', at + 1) - at - 1);
}

}  // namespace

TEST_CASE("parameter prior: the 60\" boresight prior reaches the result", "[system][prior]") {
  const Outputs& out = weighted_boresight_outputs();
  REQUIRE(out.result.summary.converged());
  for (const char* angle : {"omega", "phi", "kappa"}) {
    const auto& p = parameter(out.result, std::string("mount.m1.boresight.") + angle);
    INFO(p.name);
    CHECK(p.state == models::ParameterState::weighted);
    // 60arcsec as the project reader converts it: to the last bits.
    CHECK(p.prior_sigma == Approx(60 * kArcsecRad).epsilon(1e-14));
    CHECK(p.sigma > 0);
    CHECK(p.sigma < p.prior_sigma);  // the block determines the boresight better than 60"
  }
  const auto& lever = parameter(out.result, "mount.m1.lever.x");
  CHECK(lever.state == models::ParameterState::free);
  CHECK(lever.prior_sigma == 0);
}

TEST_CASE("parameter prior: result.json carries prior_sigma", "[system][prior]") {
  const Outputs& out = weighted_boresight_outputs();
  int weighted = 0;
  for (const json& p : out.result_json.at("parameters")) {
    const std::string name = p.at("name");
    if (name.starts_with("mount.m1.boresight.")) {
      ++weighted;
      CHECK(p.at("state") == "weighted");
      CHECK(p.at("prior_sigma").get<double>() == Approx(60 * kArcsecRad).epsilon(1e-14));
    }
    if (name == "mount.m1.lever.x") CHECK(p.at("prior_sigma").get<double>() == 0);
  }
  CHECK(weighted == 3);
}

TEST_CASE("parameter prior: the report shows the prior beside the posterior sigma",
          "[system][prior]") {
  const Outputs& out = weighted_boresight_outputs();
  const auto section = out.report.find("Auxiliary parameters\n");
  REQUIRE(section != std::string::npos);
  const auto header = out.report.find("\nparameter ", section);
  REQUIRE(header != std::string::npos);
  const std::string head =
      out.report.substr(header + 1, out.report.find('\n', header + 1) - header);
  REQUIRE(head.find("(sigma)") != std::string::npos);
  CHECK(head.find("prior") < head.find("(sigma)"));
  for (const char* angle : {"omega", "phi", "kappa"}) {
    const std::string line = report_line(out.report, std::string("mount.m1.boresight.") + angle);
    INFO(line);
    // The prior, 60.00", unbracketed, then the posterior sigma in brackets.
    CHECK(std::regex_search(line, std::regex(R"( 60\.00"\s+\()")));
    CHECK(line.ends_with("weighted"));
  }
  const std::string lever = report_line(out.report, "mount.m1.lever.x");
  INFO(lever);
  CHECK(std::regex_search(lever, std::regex(R"( -\s+\()")));  // no prior for a free parameter
}
