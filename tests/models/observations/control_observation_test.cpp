// Tests of models/observations/control_observation: 3D, planimetric and height-only control.
#include "alidade/models/observations/control_observation.hpp"

#include "models/jacobian_check.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <vector>

using namespace alidade::models;

namespace {

Eigen::VectorXd residual_of(const ControlObservationModel& model, const std::vector<double>& given,
                            const std::vector<double>& point) {
  const double* blocks[1] = {point.data()};
  Eigen::VectorXd r(model.residual_size());
  REQUIRE(model.evaluate(given.data(), blocks, r.data(), nullptr));
  return r;
}

constexpr std::array<bool, 3> k3d{true, true, true};
constexpr std::array<bool, 3> kPlanimetric{true, true, false};
constexpr std::array<bool, 3> kHeight{false, false, true};

}  // namespace

TEST_CASE("control observation: zero residual at the given coordinates", "[control_observation]") {
  // ECEF-sized coordinates: the difference of equal numbers is exactly zero.
  const std::vector<double> given{4787123.456, 159432.101, 4207654.321};
  for (const auto& mask : {k3d, kPlanimetric, kHeight}) {
    const ControlObservationModel model(mask);
    CHECK(residual_of(model, given, given).cwiseAbs().maxCoeff() == 0);
  }
  // An unobserved component is not read: its data may be anything.
  const std::vector<double> height_only{-1e30, 1e30, 4207654.321};
  CHECK(residual_of(ControlObservationModel(kHeight), height_only, given)(0) == 0);
}

TEST_CASE("control observation: hand-computed residual", "[control_observation]") {
  // Point (100.0, 200.0, 50.0), given (99.97, 200.04, 50.10):
  // residual = point - given = (0.03, -0.04, -0.10); planimetric keeps the
  // first two, height-only the last.
  const std::vector<double> given{99.97, 200.04, 50.10};
  const std::vector<double> point{100.0, 200.0, 50.0};
  const Eigen::VectorXd r3 = residual_of(ControlObservationModel(k3d), given, point);
  REQUIRE(r3.size() == 3);
  CHECK(r3(0) == Approx(0.03).epsilon(1e-10));
  CHECK(r3(1) == Approx(-0.04).epsilon(1e-10));
  CHECK(r3(2) == Approx(-0.10).epsilon(1e-10));
  const Eigen::VectorXd r2 = residual_of(ControlObservationModel(kPlanimetric), given, point);
  REQUIRE(r2.size() == 2);
  CHECK(r2(1) == Approx(-0.04).epsilon(1e-10));
  const Eigen::VectorXd r1 = residual_of(ControlObservationModel(kHeight), given, point);
  REQUIRE(r1.size() == 1);
  CHECK(r1(0) == Approx(-0.10).epsilon(1e-10));
}

TEST_CASE("control observation: Jacobians equal central differences", "[control_observation]") {
  // The residual is linear in the point: central differences with h = 1e-3 m
  // carry rounding only, eps * 4.8e6 m / 2e-3 m = 5e-7 at ECEF magnitudes.
  // Tolerance 2e-6 (the entries are 0 or 1).
  using alidade::models::test::check_jacobians;
  using alidade::models::test::compare_jacobians;
  const std::vector<double> given{4787123.456, 159432.101, 4207654.321};
  const std::vector<std::vector<double>> point{{4787123.5, 159432.0, 4207654.2}};
  for (const auto& mask : {k3d, kPlanimetric, kHeight, std::array<bool, 3>{true, false, true}}) {
    const auto c =
        compare_jacobians(ControlObservationModel(mask), given, point, {{1e-3, 1e-3, 1e-3}});
    check_jacobians(c, {2e-6});
  }
}
