// Tests of nist/nist_dataset: the reader on a real NIST file (values parsed
// exactly as printed) and errors that name FILE:LINE on bad input.
#include "alidade/nist/nist_dataset.hpp"

#include "alidade/models/input_error.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <sstream>
#include <string>

namespace {

using alidade::models::InputError;
using alidade::nist::NistDifficulty;
using alidade::nist::parse_nist_dataset;
using alidade::nist::read_nist_dataset;
using Catch::Matchers::Contains;

const std::filesystem::path kNistDir = std::filesystem::path(ALIDADE_SHARED_DATA_DIR) / "nist";

// A shortened Misra1a: the header lines the reader needs and three
// observations (so 1 degree of freedom). Line numbers matter to the tests.
const std::string kMini =
    "NIST/ITL StRD\n"                                                          // 1
    "Dataset Name:  Misra1a           (Misra1a.dat)\n"                         // 2
    "               Lower Level of Difficulty\n"                               // 3
    "  b1 =   500         250           2.3894212918E+02  2.7070075241E+00\n"  // 4
    "  b2 =     0.0001      0.0005      5.5015643181E-04  7.2668688436E-06\n"  // 5
    "Residual Sum of Squares:                    1.2455138894E-01\n"           // 6
    "Degrees of Freedom:                                1\n"                   // 7
    "Number of Observations:                            3\n"                   // 8
    "Data:   y               x\n"                                              // 9
    "      10.07E0      77.6E0\n"                                              // 10
    "      14.73E0     114.9E0\n"                                              // 11
    "      17.94E0     141.1E0\n";                                             // 12

alidade::nist::NistDataset parse(const std::string& text) {
  std::istringstream in(text);
  return parse_nist_dataset(in, "test.dat");
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("nist_dataset: Misra1a.dat parses with the certified values exactly as printed") {
  const auto path = kNistDir / "Misra1a.dat";
  if (!std::filesystem::exists(path)) {
    WARN("skipped: " << path << " is absent");
    return;
  }
  const auto d = read_nist_dataset(path);
  CHECK(d.name == "Misra1a");
  CHECK(d.file == path.string());
  CHECK(d.difficulty == NistDifficulty::lower);
  REQUIRE(d.parameter_count() == 2);
  CHECK(d.start1 == std::vector<double>{500, 0.0001});
  CHECK(d.start2 == std::vector<double>{250, 0.0005});
  // The reader must round the decimal text exactly as the compiler does.
  CHECK(d.certified_values == std::vector<double>{2.3894212918E+02, 5.5015643181E-04});
  CHECK(d.certified_sds == std::vector<double>{2.7070075241E+00, 7.2668688436E-06});
  CHECK(d.residual_sum_of_squares == 1.2455138894E-01);
  CHECK(d.degrees_of_freedom == 12);
  CHECK(d.predictor_count == 1);
  REQUIRE(d.observation_count() == 14);
  CHECK(d.y.front() == 10.07);
  CHECK(d.predictors(0)[0] == 77.6);
  CHECK(d.y.back() == 81.78);
  CHECK(d.predictors(13)[0] == 760.0);
}

TEST_CASE("nist_dataset: Nelson.dat has two predictors and average difficulty") {
  const auto path = kNistDir / "Nelson.dat";
  if (!std::filesystem::exists(path)) {
    WARN("skipped: " << path << " is absent");
    return;
  }
  const auto d = read_nist_dataset(path);
  CHECK(d.difficulty == NistDifficulty::average);
  CHECK(d.predictor_count == 2);
  REQUIRE(d.observation_count() == 128);
  CHECK(d.y[0] == 15.0);
  CHECK(d.predictors(0)[0] == 1.0);
  CHECK(d.predictors(0)[1] == 180.0);
  CHECK(d.certified_values[2] == -5.7701013174E-02);
}

TEST_CASE("nist_dataset: the shortened file parses") {
  const auto d = parse(kMini);
  CHECK(d.name == "Misra1a");
  CHECK(d.observation_count() == 3);
  CHECK(d.y[2] == 17.94);
  CHECK(d.predictors(2)[0] == 141.1);
}

TEST_CASE("nist_dataset: bad input errors name the file and line") {
  SECTION("a malformed number in the data") {
    REQUIRE_THROWS_MATCHES(
        parse(replace(kMini, "14.73E0", "14.73Q0")), InputError,
        Catch::Matchers::Message(
            "test.dat:11: expected a number for the response y (got '14.73Q0')"));
  }
  SECTION("a data line with a wrong number of columns") {
    REQUIRE_THROWS_WITH(parse(replace(kMini, "114.9E0", "114.9E0 3.0")), Contains("test.dat:11:"));
  }
  SECTION("parameters out of order") {
    REQUIRE_THROWS_WITH(parse(replace(kMini, "  b2 =", "  b3 =")),
                        Contains("test.dat:5: expected parameter b2") && Contains("'b3'"));
  }
  SECTION("a parameter line without its standard deviation") {
    REQUIRE_THROWS_WITH(parse(replace(kMini, "  7.2668688436E-06", "")), Contains("test.dat:5:"));
  }
  SECTION("an unknown problem name") {
    REQUIRE_THROWS_WITH(parse(replace(kMini, "Misra1a  ", "Misra9z  ")),
                        Contains("test.dat:2: not a NIST StRD") && Contains("'Misra9z'"));
  }
  SECTION("a parameter count that does not match the model") {
    std::string text = replace(
        kMini, "  b2 =     0.0001      0.0005      5.5015643181E-04  7.2668688436E-06\n", "");
    text = replace(text, "Freedom:                                1",
                   "Freedom:                                2");
    REQUIRE_THROWS_WITH(parse(text), Contains("test.dat:2: the model of Misra1a has 2 parameters"));
  }
  SECTION("a missing residual sum of squares") {
    REQUIRE_THROWS_WITH(parse(replace(kMini, "Residual Sum of Squares:", "Residual Sum:")),
                        Contains("test.dat:12: end of file without 'Residual Sum of Squares:'"));
  }
  SECTION("fewer observations than announced") {
    REQUIRE_THROWS_WITH(parse(replace(kMini, "      17.94E0     141.1E0\n", "")),
                        Contains("test.dat:11: the file announces 3 observations but holds 2"));
  }
  SECTION("a file that cannot be opened") {
    REQUIRE_THROWS_WITH(read_nist_dataset("/nonexistent/Misra1a.dat"),
                        Contains("/nonexistent/Misra1a.dat: cannot open"));
  }
}
