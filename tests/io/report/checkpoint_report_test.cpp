// Tests of the check-point numbers in report.txt and checkpoint_differences.svg:
// both format the result's statistics (models/pipeline/checkpoint_statistics.hpp),
// so they agree when a coordinate is not given, and every difference in
// report.txt has the sign computed - given.
#include "alidade/io/report/report_text.hpp"
#include "alidade/io/report/svg_plots.hpp"
#include "alidade/models/pipeline/point_residuals.hpp"
#include "io/report/hand_built_result.hpp"
#include "text_file_search.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

using namespace alidade;
namespace fs = std::filesystem;

namespace {

std::string report_of(const models::AdjustmentResult& result) {
  std::ostringstream out;
  io::write_report(result, out);
  return out.str();
}

// The words of the first line that starts with `first` after `heading`.
std::vector<std::string> row(const std::string& text, const std::string& heading,
                             const std::string& first) {
  const auto section = text.find(heading + "\n");
  REQUIRE(section != std::string::npos);
  const auto start = text.find("\n" + first + " ", section);
  REQUIRE(start != std::string::npos);
  std::istringstream line(text.substr(start + 1, text.find('\n', start + 1) - start - 1));
  std::vector<std::string> words;
  for (std::string word; line >> word;) words.push_back(word);
  return words;
}

// The RMS X, Y, H of checkpoint_differences.svg's title.
std::vector<std::string> plot_rms(const models::AdjustmentResult& result) {
  const fs::path dir = fs::temp_directory_path() / "alidade_checkpoint_report_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  io::write_plots(result, dir);
  const std::string svg = testing::read_text(dir / "checkpoint_differences.svg");
  std::vector<std::string> rms;
  auto at = svg.find("Check points, given - intersected: ");
  for (const std::string axis : {"RMS X ", ", Y ", ", H "}) {
    REQUIRE(at != std::string::npos);
    at = svg.find(axis, at);
    REQUIRE(at != std::string::npos);
    at += axis.size();
    rms.push_back(svg.substr(at, svg.find(" m", at) - at));
  }
  return rms;
}

const char* const kCheckTable = "Check points: intersected - given";

}  // namespace

TEST_CASE("a check point without a height: report and plot give the same RMS per axis") {
  models::AdjustmentResult result = alidade::test::hand_built_result();
  result.checkpoints[1].difference.z() = std::numeric_limits<double>::quiet_NaN();  // k2
  result.checkpoint_statistics = models::checkpoint_statistics(result);
  const std::string text = report_of(result);
  const std::vector<std::string> report_rms = row(text, kCheckTable, "RMS");
  REQUIRE(report_rms.size() == 5);  // RMS X Y H and the points compared
  const std::vector<std::string> plot = plot_rms(result);
  CHECK(std::vector<std::string>(report_rms.begin() + 1, report_rms.begin() + 4) == plot);
  CHECK(plot[2] == "0.210");  // H of k1 alone: |given - intersected| = 0.21
  CHECK(plot[0] == "0.092");  // X: sqrt((0.12^2 + 0.05^2) / 2)
  CHECK(row(text, kCheckTable, "k2")[3] == "-");
  CHECK(text.find("over 2 / 2 / 1 in X / Y / H") != std::string::npos);
}

TEST_CASE("report.txt: check-point differences and point residuals are both computed - given") {
  models::AdjustmentResult result = alidade::test::hand_built_result();
  result.point_residuals = {
      {"k1", models::PointKind::check, Eigen::Vector3d::Zero(), {}},
  };
  models::set_point_coordinate_residuals(result, result.point_residuals);
  const std::string text = report_of(result);
  const std::vector<std::string> difference = row(text, kCheckTable, "k1");
  const std::vector<std::string> residual =
      row(text, "Control and check points: residuals of coordinates and rays", "k1");
  // k1 is given 0.12 m east of where it is intersected (given - intersected 0.12).
  CHECK(difference[1] == "-0.120");
  CHECK(difference[2] == "0.080");
  CHECK(difference[3] == "-0.210");
  REQUIRE(residual.size() >= 5);  // k1 check vX vY vZ rays
  CHECK(std::vector<std::string>(difference.begin() + 1, difference.begin() + 4) ==
        std::vector<std::string>(residual.begin() + 2, residual.begin() + 5));
}
