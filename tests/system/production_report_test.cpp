// The report a production photogrammetrist reads, on examples/calibration:
// every section is present, and in each one value printed equals the value
// result.json holds at the printed precision. Where the value can also be
// had independently of the section's code (the project file's records and
// its sigma record, the parameters' sigmas, the check-point differences, the
// observations' residuals), the JSON value is checked against that too, so a
// wrong summary cannot pass by being wrong in both outputs.
#include "alidade/io/project/project_parser.hpp"
#include "alidade/io/report/report_text.hpp"
#include "alidade/io/report/result_json.hpp"
#include "alidade/models/pipeline/adjust_block.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

using namespace alidade;
using json = nlohmann::json;

namespace {

const std::string kProject =
    std::string(ALIDADE_SOURCE_DIR) + "/examples/calibration/calibration.adj";

struct Outputs {
  std::string report;
  json result;
};

// The adjustment as `alidade adjust` runs it, its run record as the command fills it.
const Outputs& calibration_outputs() {
  static const Outputs outputs = [] {
    models::AdjustOptions options;
    options.project = kProject;
    options.threads = 2;
    models::AdjustmentResult result = models::adjust_block(io::parse_project(kProject), options);
    result.run = {"alidade", "0.1.0", models::utc_now_iso8601(), "alidade adjust " + kProject};
    std::ostringstream report, result_json;
    io::write_report(result, report);
    io::write_result_json(result, result_json);
    return Outputs{report.str(), json::parse(result_json.str())};
  }();
  return outputs;
}

// The report's section under `title` (up to the next heading).
std::string section(const std::string& report, const std::string& title) {
  const std::string heading = "\n" + title + "\n" + std::string(title.size(), '=') + "\n";
  const auto start = report.find(heading);
  if (start == std::string::npos) return {};
  const auto end = report.find("\n=", start + heading.size());
  const auto next = end == std::string::npos ? report.size() : report.rfind('\n', end - 1);
  std::string body = report.substr(start + heading.size(), next - start - heading.size());
  while (body.ends_with('\n')) body.pop_back();
  return body;
}

// The whitespace-separated fields of the first line of `text` that starts with `prefix`.
std::vector<std::string> fields_of_line(const std::string& text, const std::string& prefix) {
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);)
    if (line.starts_with(prefix)) {
      std::istringstream words(line);
      std::vector<std::string> fields;
      for (std::string w; words >> w;) fields.push_back(w);
      return fields;
    }
  return {};
}

std::string fixed(double value, int decimals) {
  return fmt::format("{:.{}f}", value, decimals);
}

const json& find(const json& array, const std::string& key, const std::string& value) {
  static const json kNull;
  for (const auto& entry : array)
    if (entry.at(key) == value) return entry;
  return kNull;
}

int records_in_project(const std::string& name) {
  std::ifstream in(kProject);
  int n = 0;
  for (std::string line; std::getline(in, line);) n += line.starts_with(name + " ");
  return n;
}

}  // namespace

TEST_CASE("production report: run information equals result.json", "[system][report]") {
  const auto& [report, result] = calibration_outputs();
  const std::string run = section(report, "Run");
  REQUIRE_FALSE(run.empty());
  CHECK(run.find("command line                " +
                 result["run"]["command_line"].get<std::string>()) != std::string::npos);
  CHECK(fields_of_line(run, "started (UTC)").back() == result["run"]["started_utc"]);
  CHECK(fields_of_line(run, "program") == std::vector<std::string>{"program", "alidade", "0.1.0"});
}

TEST_CASE("production report: counts leave the check-point rays out of the observations",
          "[system][report]") {
  const auto& [report, result] = calibration_outputs();
  const std::string summary = section(report, "Project summary");
  const auto& counts = result["counts"];
  CHECK(fields_of_line(summary, "check-point rays").back() ==
        std::to_string(counts["check_point_rays"].get<int>()));
  CHECK(fields_of_line(summary, "image observations").back() ==
        std::to_string(counts["image_observations"].get<int>()));
  // Independent: the project's image records, and the rays the check-point table counts.
  CHECK(counts["image_observations"].get<int>() + counts["check_point_rays"].get<int>() ==
        records_in_project("image"));
  int check_rays = 0;
  for (const auto& c : result["checkpoints"]) check_rays += c["rays"].get<int>();
  CHECK(counts["check_point_rays"] == check_rays);
  int image_entries = 0;
  for (const auto& o : result["observations"]) image_entries += o["kind"] == "image";
  CHECK(counts["image_observations"] == image_entries);
}

TEST_CASE("production report: a priori sigmas and their source", "[system][report]") {
  const auto& [report, result] = calibration_outputs();
  const std::string sigmas = section(report, "A priori standard deviations");
  REQUIRE_FALSE(sigmas.empty());
  const json& image = find(result["a_priori_sigmas"], "group", "image.cam");
  REQUIRE_FALSE(image.is_null());
  const auto fields = fields_of_line(sigmas, "image.cam");
  REQUIRE(fields.size() >= 6);
  CHECK(fields[3] == "x");
  CHECK(fields[4] == fixed(image["smallest"][0].get<double>() * 1e6, 2));
  // Independent: the project's `sigma image=3.6e-06` on line 5.
  CHECK(image["smallest"][0].get<double>() == Approx(3.6e-6).epsilon(1e-12));
  CHECK(image["largest"][0] == image["smallest"][0]);
  CHECK(image["source"].get<std::string>().ends_with("calibration.adj:5"));
  CHECK(sigmas.find(image["source"].get<std::string>()) != std::string::npos);
}

TEST_CASE("production report: the iteration log labels its solves", "[system][report]") {
  const auto& [report, result] = calibration_outputs();
  const std::string iterations = section(report, "Iterations");
  const auto& rounds = result["run"]["rounds"];
  REQUIRE(rounds.size() == 1);  // robust, vce and snooping are off in the example
  CHECK(rounds[0]["label"] == "initial adjustment");
  CHECK(iterations.find("-- initial adjustment\n") != std::string::npos);
  CHECK(rounds[0]["log_entries"].get<int>() == result["iterations"].get<int>());
}

TEST_CASE("production report: precision summary equals result.json and the parameters' sigmas",
          "[system][report]") {
  const auto& [report, result] = calibration_outputs();
  const std::string precision = section(report, "Precision summary");
  REQUIRE_FALSE(precision.empty());
  const auto& sigmas = result["precision"]["sigmas"];
  const json* position_x = nullptr;
  for (const auto& s : sigmas)
    if (s["quantity"] == "photo position" && s["component"] == "X") position_x = &s;
  REQUIRE(position_x != nullptr);
  const auto row = fields_of_line(precision, "photo position   X");
  REQUIRE(row.size() == 8);
  CHECK(row[4] == fixed((*position_x)["mean"].get<double>(), 4));
  CHECK(row[5] == fixed((*position_x)["largest"].get<double>(), 4));
  CHECK(row[7] == (*position_x)["worst"]);
  // Independent: the largest and mean sigma of the photo.*.X parameters.
  double largest = 0, sum = 0;
  int n = 0;
  for (const auto& p : result["parameters"]) {
    const std::string name = p["name"];
    if (!name.starts_with("photo.") || !name.ends_with(".X") || p["state"] == "fixed") continue;
    largest = std::max(largest, p["sigma"].get<double>());
    sum += p["sigma"].get<double>();
    ++n;
  }
  CHECK((*position_x)["count"] == n);
  CHECK((*position_x)["largest"].get<double>() == largest);
  CHECK((*position_x)["mean"].get<double>() == Approx(sum / n).epsilon(1e-12));
  const json& image = find(result["precision"]["external"], "group", "image");
  REQUIRE_FALSE(image.is_null());
  CHECK(fields_of_line(precision, "image ")[1] == fixed(image["largest"].get<double>(), 2));
}

TEST_CASE("production report: residuals of control and check points and their rays",
          "[system][report]") {
  const auto& [report, result] = calibration_outputs();
  const std::string points =
      section(report, "Control and check points: residuals of coordinates and rays");
  REQUIRE_FALSE(points.empty());
  const json& c1 = find(result["point_residuals"], "point", "c1");
  const json& k1 = find(result["point_residuals"], "point", "k1");
  REQUIRE_FALSE(c1.is_null());
  REQUIRE_FALSE(k1.is_null());
  const auto c1_row = fields_of_line(points, "c1 ");
  REQUIRE(c1_row.size() == 6);
  CHECK(c1_row[2] == fixed(c1["residual"][0].get<double>(), 3));
  // Independent: the control observation's residual and the image observations of c1.
  int rays = 0;
  for (const auto& o : result["observations"]) {
    if (o["point"] != "c1") continue;
    if (o["kind"] == "image") ++rays;
    if (o["kind"] == "control") CHECK(o["residual"][0] == c1["residual"][0]);
  }
  CHECK(c1["rays"].size() == static_cast<std::size_t>(rays));
  CHECK(c1_row[5] == std::to_string(rays));
  // Check point k1: intersected - given, the negated check-point difference.
  const json& checkpoint = find(result["checkpoints"], "point", "k1");
  CHECK(k1["residual"][2].get<double>() == -checkpoint["difference"][2].get<double>());
  CHECK(fields_of_line(points, "k1 ")[4] == fixed(k1["residual"][2].get<double>(), 3));
  // Its rays' image residuals at the intersection: of the size of the image noise
  // (3.6 um): below 5 sigma = 18 um at every ray of a well-intersected point.
  REQUIRE_FALSE(k1["rays"].empty());
  for (const auto& ray : k1["rays"])
    for (const auto& v : ray["residual"]) CHECK(std::fabs(v.get<double>()) < 18e-6);
}

TEST_CASE("production report: GPS and IMU residuals per photo strip by strip", "[system][report]") {
  const auto& [report, result] = calibration_outputs();
  const std::string photos = section(report, "GPS and IMU residuals per photo, strip by strip");
  REQUIRE_FALSE(photos.empty());
  CHECK(photos.find("\nstrip f1s1\n") != std::string::npos);
  CHECK(photos.find("\nstrip f2x1\n") != std::string::npos);
  const auto row = fields_of_line(photos, "f1s1_01 ");
  REQUIRE(row.size() == 7);
  for (const auto& o : result["observations"]) {
    if (o["photo"] != "f1s1_01") continue;
    if (o["kind"] == "gps") CHECK(row[1] == fixed(o["residual"][0].get<double>(), 3));
    if (o["kind"] == "imu")
      CHECK(row[6] == fixed(o["residual"][2].get<double>() * 180 / std::numbers::pi * 3600, 2));
  }
}

TEST_CASE("production report: fixed drift parameters folded into one line", "[system][report]") {
  const auto& [report, result] = calibration_outputs();
  const std::string auxiliary = section(report, "Auxiliary parameters");
  int fixed_drifts = 0;
  for (const auto& p : result["parameters"])
    fixed_drifts += p["name"].get<std::string>().starts_with("imu_drift.") && p["state"] == "fixed";
  REQUIRE(fixed_drifts >= 3);
  // Folded per value: the offsets (an angle) and the rates of roll and pitch
  // (an angular rate) are two lines whose counts add up to the fixed drifts.
  int folded = 0;
  std::istringstream lines(auxiliary);
  for (std::string line; std::getline(lines, line);)
    if (line.find(" imu_drift parameters fixed at ") != std::string::npos)
      folded += std::stoi(line.substr(0, line.find(' ')));
  CHECK(folded == fixed_drifts);
  CHECK(auxiliary.find("imu_drift.f1s1.rate.roll") == std::string::npos);
  CHECK(auxiliary.find("imu_drift.*.rate.roll") != std::string::npos);
}

TEST_CASE("production report: timing covers the phases and convergence says it once",
          "[system][report]") {
  const auto& [report, result] = calibration_outputs();
  const std::string timing = section(report, "Timing");
  double total = 0;
  for (const auto& phase : result["run"]["phases"]) total += phase["seconds"].get<double>();
  CHECK(fields_of_line(timing, "total").back() == fixed(total, 3));
  for (const char* phase :
       {"approximations", "problem set-up", "solve", "cofactors", "reliability", "result assembly"})
    CHECK_FALSE(fields_of_line(timing, phase).empty());
  CHECK(section(report, "Convergence") == "converged");
}
