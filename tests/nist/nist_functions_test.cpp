// Tests of nist/nist_functions: lookup, one value per function against an
// independent evaluation, and every analytic gradient against central
// differences, all at the certified parameter values.
#include "alidade/nist/nist_functions.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <set>
#include <string>
#include <vector>

namespace {

using alidade::nist::nist_function;
using alidade::nist::nist_function_names;

struct Case {
  std::string name;
  std::vector<double> certified;       // b1..bp as printed in the NIST file
  std::vector<std::vector<double>> x;  // first, middle and last data row's predictors
  double value_at_middle;              // f(x_middle; certified), see below
};

// value_at_middle was computed independently of this code: with Python's
// mpmath at 40 significant digits, from the formula as printed in each NIST
// file (Roszman1: atan(b3/(x-b4)) + pi, the branch of the shared data's b1,
// since x - b4 < 0 there), rounded to 17 digits.
const std::vector<Case> kCases = {
    {"Misra1a",
     {2.3894212918E+02, 5.5015643181E-04},
     {{77.6E0}, {378.4E0}, {760.0E0}},
     4.4906423603357874e+1},
    {"Chwirut2",
     {1.6657666537E-01, 5.1653291286E-03, 1.2150007096E-02},
     {{0.500E0}, {.500E0}, {1.750E0}},
     8.1855746144550265e+1},
    {"Chwirut1",
     {1.9027818370E-01, 6.1314004477E-03, 1.0530908399E-02},
     {{0.5000E0}, {6.0000E0}, {1.7500E0}},
     4.6061766013727762},
    {"Lanczos3",
     {8.6816414977E-02, 9.5498101505E-01, 8.4400777463E-01, 2.9515951832E+00, 1.5825685901E+00,
      4.9863565084E+00},
     {{0.00000E+00}, {6.00000E-01}, {1.15000E+00}},
     2.7201430718017838e-1},
    {"Gauss1",
     {9.8778210871E+01, 1.0497276517E-02, 1.0048990633E+02, 6.7481111276E+01, 2.3129773360E+01,
      7.1994503004E+01, 1.7899805021E+02, 1.8389389025E+01},
     {{1.000000}, {126.0000}, {250.0000}},
     2.650171990469935e+1},
    {"Gauss2",
     {9.9018328406E+01, 1.0994945399E-02, 1.0188022528E+02, 1.0703095519E+02, 2.3578584029E+01,
      7.2045589471E+01, 1.5327010194E+02, 1.9525972636E+01},
     {{1.000000}, {126.0000}, {250.0000}},
     8.8356560923219191e+1},
    {"DanWood",
     {7.6886226176E-01, 3.8604055871E+00},
     {{1.309E0}, {1.565E0}, {1.680E0}},
     4.332641916607576},
    {"Misra1b",
     {3.3799746163E+02, 3.9039091287E-04},
     {{77.6E0}, {378.4E0}, {760.0E0}},
     4.48969872438175e+1},
    {"Kirby2",
     {1.6745063063E+00, -1.3927397867E-01, 2.5961181191E-03, -1.7241811870E-03, 2.1664802578E-05},
     {{9.65E0}, {199.97E0}, {371.30E0}},
     5.1025324997869332e+1},
    {"Hahn1",
     {1.0776351733E+00, -1.2269296921E-01, 4.0863750610E-03, -1.4262662514E-06, -5.7609940901E-03,
      2.4053735503E-04, -1.2314450199E-07},
     {{24.41E0}, {117.37E0}, {848.23E0}},
     1.1826729407512868e+1},
    {"Nelson",
     {2.5906836021E+00, 5.6177717026E-09, -5.7701013174E-02},
     {{1E0, 180E0}, {16E0, 180E0}, {64E0, 275E0}},
     2.5877705667106222},
    {"MGH17",
     {3.7541005211E-01, 1.9358469127E+00, -1.4646871366E+00, 1.2867534640E-02, 2.2122699662E-02},
     {{0.000000E+00}, {1.600000E+02}, {3.200000E+02}},
     5.7992522201818509e-1},
    {"Lanczos1",
     {9.5100000027E-02, 1.0000000001E+00, 8.6070000013E-01, 3.0000000002E+00, 1.5575999998E+00,
      5.0000000001E+00},
     {{0.000000000000E+00}, {6.000000000000E-01}, {1.150000000000E+00}},
     2.7201307737613853e-1},
    {"Lanczos2",
     {9.6251029939E-02, 1.0057332849E+00, 8.6424689056E-01, 3.0078283915E+00, 1.5529016879E+00,
      5.0028798100E+00},
     {{0.00000E+00}, {6.00000E-01}, {1.15000E+00}},
     2.7201284243991759e-1},
    {"Gauss3",
     {9.8940368970E+01, 1.0945879335E-02, 1.0069553078E+02, 1.1163619459E+02, 2.3300500029E+01,
      7.3705031418E+01, 1.4776164251E+02, 1.9668221230E+01},
     {{1.000000}, {126.0000}, {250.0000}},
     1.1544065846397898e+2},
    {"Misra1c",
     {6.3642725809E+02, 2.0813627256E-04},
     {{77.6E0}, {378.4E0}, {760.0E0}},
     4.4886077862640298e+1},
    {"Misra1d",
     {4.3736970754E+02, 3.0227324449E-04},
     {{77.6E0}, {378.4E0}, {760.0E0}},
     4.4891710154761157e+1},
    {"Roszman1",
     {1.20196866396E-0, -6.1953516256E-06, 1.2044556708E+03, -1.8134269537E+02},
     {{-4868.68}, {-1495.85}, {-464.17}},
     4.2880346120324089e-1},
    {"ENSO",
     {1.0510749193E+01, 3.0762128085E+00, 5.3280138227E-01, 4.4311088700E+01, -1.6231428586E+00,
      5.2554493756E-01, 2.6887614440E+01, 2.1232288488E-01, 1.4966870418E+00},
     {{1.000000}, {85.00000}, {168.0000}},
     1.3151826886662896e+1},
    {"MGH09",
     {1.9280693458E-01, 1.9128232873E-01, 1.2305650693E-01, 1.3606233068E-01},
     {{4.000000E+00}, {1.670000E-01}, {6.250000E-02}},
     6.2526479782624117e-2},
    {"Thurber",
     {1.2881396800E+03, 1.4910792535E+03, 5.8323836877E+02, 7.5416644291E+01, 9.6629502864E-01,
      3.9797285797E-01, 4.9727297349E-02},
     {{-3.067E0}, {-0.915E0}, {2.200E0}},
     8.6224571488531383e+2},
    {"BoxBOD", {2.1380940889E+02, 5.4723748542E-01}, {{1}, {5}, {10}}, 1.9995092530357587e+2},
    {"Rat42",
     {7.2462237576E+01, 2.6180768402E+00, 6.7359200066E-02},
     {{9.000E0}, {42.000E0}, {79.000E0}},
     4.0039554631587142e+1},
    {"MGH10",
     {5.6096364710E-03, 6.1813463463E+03, 3.4522363462E+02},
     {{5.000000E+01}, {9.000000E+01}, {1.250000E+02}},
     8.2619886937138256e+3},
    {"Eckerle4",
     {1.5543827178E+00, 4.0888321754E+00, 4.5154121844E+02},
     {{400.000000E0}, {450.000000E0}, {500.000000E0}},
     3.5408425509284126e-1},
    {"Rat43",
     {6.9964151270E+02, 5.2771253025E+00, 7.5962938329E-01, 1.2792483859E+00},
     {{1.0E0}, {8.0E0}, {15.0E0}},
     5.2345625929064932e+2},
    {"Bennett5",
     {-2.5235058043E+03, 4.6736564644E+01, 9.3218483193E-01},
     {{7.447168E0}, {11.594420E0}, {12.272240E0}},
     -3.2183868695069886e+1},

};

}  // namespace

TEST_CASE("nist_functions: the 27 StRD problems are found by name with their sizes") {
  REQUIRE(nist_function_names().size() == 27);
  REQUIRE(kCases.size() == 27);
  std::set<std::string> tested;
  for (const Case& c : kCases) tested.insert(c.name);
  for (std::string_view name : nist_function_names()) {
    INFO(name);
    CHECK(tested.count(std::string(name)) == 1);
  }
  for (const Case& c : kCases) {
    INFO(c.name);
    const auto f = nist_function(c.name);
    REQUIRE(f);
    CHECK(f->name() == c.name);
    CHECK(f->parameter_count() == static_cast<int>(c.certified.size()));
    CHECK(f->predictor_count() == static_cast<int>(c.x[0].size()));
  }
  CHECK_FALSE(nist_function("Misra1e"));
  CHECK_FALSE(nist_function("misra1a"));
}

TEST_CASE("nist_functions: Nelson is fitted in log(y), every other problem in y") {
  for (std::string_view name : nist_function_names()) {
    INFO(name);
    const double expected = name == "Nelson" ? std::log(15.0) : 15.0;
    CHECK(nist_function(name)->response(15.0) == expected);
  }
}

TEST_CASE("nist_functions: value at the certified parameters matches an independent evaluation") {
  // The double evaluation of these closed forms is accurate to a few dozen
  // ulps times the cancellation among their terms (at most ~10 here), well
  // below 1e-13 relative; a wrong formula or branch (Roszman1 off by one)
  // is off by far more.
  for (const Case& c : kCases) {
    INFO(c.name);
    const double f = nist_function(c.name)->evaluate(c.x[1], c.certified, nullptr);
    CHECK(std::abs(f - c.value_at_middle) <= 1e-13 * std::abs(c.value_at_middle));
  }
}

TEST_CASE("nist_functions: the value does not depend on whether the gradient is requested") {
  for (const Case& c : kCases) {
    INFO(c.name);
    const auto f = nist_function(c.name);
    std::vector<double> g(c.certified.size());
    CHECK(f->evaluate(c.x[1], c.certified, g.data()) == f->evaluate(c.x[1], c.certified, nullptr));
  }
}

TEST_CASE("nist_functions: analytic gradients equal central differences at the certified values") {
  // Compared as sensitivities s_j = b_j * df/db_j (the change of f per
  // relative change of b_j). The step h_j = delta * |b_j| * min(1, |f/s_j|),
  // delta = 1e-6, changes f by at most delta relative (the tails of Eckerle4,
  // where |s_j/f| ~ 1e3, need the reduction). Then the truncation error of
  // the central difference is ~delta^2/6 ~ 1e-13 of max(|f|, |s_j|), and its
  // rounding error ~eps/delta * c * max(|f|, |s_j|) ~ 1e-10 * c with a
  // cancellation factor c <= 10 among the terms of f here. The bound
  // 1e-7 * (|f| + |s_j|) leaves a margin of 100 over both, while a wrong
  // factor or sign in a derivative is an error of order one.
  constexpr double kDelta = 1e-6;
  constexpr double kTolerance = 1e-7;
  for (const Case& c : kCases) {
    const auto f = nist_function(c.name);
    for (const std::vector<double>& x : c.x) {
      const double value = f->evaluate(x, c.certified, nullptr);
      std::vector<double> g(c.certified.size());
      f->evaluate(x, c.certified, g.data());
      for (std::size_t j = 0; j < c.certified.size(); ++j) {
        const double s_analytic = c.certified[j] * g[j];
        const double shrink =
            std::abs(s_analytic) > std::abs(value) ? std::abs(value / s_analytic) : 1.0;
        const double h = kDelta * std::abs(c.certified[j]) * shrink;
        std::vector<double> plus = c.certified;
        std::vector<double> minus = c.certified;
        plus[j] += h;
        minus[j] -= h;
        const double numeric =
            (f->evaluate(x, plus, nullptr) - f->evaluate(x, minus, nullptr)) / (plus[j] - minus[j]);
        const double s_numeric = c.certified[j] * numeric;
        INFO(c.name << " x1=" << x[0] << " b" << j + 1 << ": analytic " << g[j] << ", numeric "
                    << numeric);
        CHECK(std::abs(s_analytic - s_numeric) <=
              kTolerance * (std::abs(value) + std::abs(s_analytic)));
      }
    }
  }
}
