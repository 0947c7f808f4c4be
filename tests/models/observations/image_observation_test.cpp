// Tests of models/observations/image_observation: collinearity in geocentric, utm and local frames.
#include "alidade/models/observations/image_observation.hpp"

#include "alidade/models/geometry/frames.hpp"
#include "alidade/models/geometry/rotation.hpp"
#include "models/jacobian_check.hpp"

#include <catch2/catch.hpp>

#include <numbers>
#include <vector>

using namespace alidade::models;

namespace {

constexpr double kDeg = std::numbers::pi / 180;

Frame make_frame(FrameKind kind) {
  Frame f;
  f.kind = kind;
  f.utm_zone = 31;
  f.origin_lat = 41.5 * kDeg;
  f.origin_lon = 2.0 * kDeg;
  return f;
}

// A calibrated aerial camera: c = 153.5 mm, principal point offset, Brown terms
// giving corrections of some micrometres at the format corner.
std::vector<double> brown_block() {
  return {0.1535, 2e-5, -1.5e-5, 5.0, -300.0, 2e4, 1e-4, -2e-4};
}

std::vector<double> ebner_block() {
  return {0.1535, 2e-5, -1.5e-5, 1e-4, -2e-4, 1e-3, -2e-3, 1e-3,
          2e-3,   1e-2, -2e-2,   3e-2, -1e-2, 0.1,  -0.2};
}

// Evaluates a model at one state; returns the residual.
Eigen::Vector2d residual_of(const alidade::lsq::ObservationModel& model, const Eigen::Vector2d& xy,
                            const std::vector<double>& eo, const Eigen::Vector3d& point,
                            const std::vector<double>& calibration) {
  const double* blocks[3] = {eo.data(), point.data(), calibration.data()};
  Eigen::Vector2d r;
  REQUIRE(model.evaluate(xy.data(), blocks, r.data(), nullptr));
  return r;
}

}  // namespace

TEST_CASE("image observation: zero residual at a simulated true state", "[image_observation]") {
  const Eigen::Vector2d xy(0.0712, -0.0534);  // measured point near the format corner
  SECTION("geocentric: point on the ray T R v of the measured point") {
    const ImageObservationModel<BrownCalibration> model(make_frame(FrameKind::geocentric), {});
    const Geodetic centre{41.6 * kDeg, 1.9 * kDeg, 3000.0};
    const Eigen::Vector3d x0 = ecef_from_geodetic(centre);
    const Eigen::Vector3d opk(0.02, -0.015, 1.3);
    const std::vector<double> eo{x0(0), x0(1), x0(2), opk(0), opk(1), opk(2)};
    const std::vector<double> cal = brown_block();
    const Eigen::Vector3d v = image_vector(
        BrownCalibration{}, Eigen::Map<const BrownCalibration::Block>(cal.data()), xy, nullptr);
    // Image vector scaled to about 3 km in object space, rotated into ECEF.
    const Eigen::Vector3d point =
        x0 + 2e4 * ecef_from_enu(centre.lat_rad, centre.lon_rad) * rotation_opk(opk) * v;
    // |residual| is rounding of image coordinates from ECEF differences:
    // eps * 6.4e6 m * c / 3000 m = 7e-14 m. Tolerance 1e-12 m.
    CHECK(residual_of(model, xy, eo, point, cal).norm() < 1e-12);
  }
  SECTION("utm and local: measured point found by iterating x = x0 - c u_x/u_z + dx(x)") {
    for (FrameKind kind : {FrameKind::utm, FrameKind::local}) {
      const EbnerCalibration ebner{0.09};
      const ImageObservationModel<BrownCalibration> brown_model(make_frame(kind), {});
      const ImageObservationModel<EbnerCalibration> ebner_model(make_frame(kind), ebner);
      const std::vector<double> eo{431000.0, 4605000.0, 3000.0, -0.01, 0.03, -2.0};
      const Eigen::Vector3d point(431400.0, 4604700.0, 250.0);
      const Eigen::Vector3d u = rotation_opk(Eigen::Vector3d(eo[3], eo[4], eo[5])).transpose() *
                                (point - Eigen::Vector3d(eo[0], eo[1], eo[2]));
      const auto simulate = [&](const auto& calibration_model, const std::vector<double>& cal) {
        using Calibration = std::decay_t<decltype(calibration_model)>;
        const Eigen::Map<const typename Calibration::Block> block(cal.data());
        const Eigen::Vector2d ideal =
            Eigen::Vector2d(cal[1], cal[2]) - cal[0] * Eigen::Vector2d(u(0), u(1)) / u(2);
        Eigen::Vector2d measured = ideal;
        // The correction changes by < 1e-3 per unit change of the point:
        // 20 iterations reach the fixed point to rounding.
        for (int i = 0; i < 20; ++i)
          measured = ideal + calibration_model.correction(block, measured, nullptr);
        return measured;
      };
      const std::vector<double> brown = brown_block();
      const std::vector<double> eb = ebner_block();
      // Rounding only: eps * 0.1 m image scale, tolerance 1e-15 m.
      CHECK(residual_of(brown_model, simulate(BrownCalibration{}, brown), eo, point, brown).norm() <
            1e-15);
      CHECK(residual_of(ebner_model, simulate(ebner, eb), eo, point, eb).norm() < 1e-15);
    }
  }
}

TEST_CASE("image observation: hand-computed residual", "[image_observation]") {
  // Local frame, projection centre (0, 0, 1000), omega = phi = 0, kappa = 90 deg,
  // so R = [0 -1 0; 1 0 0; 0 0 1] and u = R^T (P - X0) = (dY, -dX, dZ).
  // Point (100, 50, 0): dX = (100, 50, -1000), u = (50, -100, -1000).
  // c = 0.1, x0 = 1e-4, y0 = 0, k1 = 10 m^-2, other terms 0.
  // Measured (0.0051, -0.0100): xb = 0.005, yb = -0.01, r2 = 1.25e-4,
  // rho = k1 r2 = 1.25e-3, dx = xb rho = 6.25e-6, dy = yb rho = -1.25e-5.
  // computed x = x0 + dx - c u_x/u_z = 1e-4 + 6.25e-6 + 0.005 = 0.00510625
  // computed y = y0 + dy - c u_y/u_z = -1.25e-5 - 0.01 = -0.0100125
  // residual = computed - measured = (6.25e-6, -1.25e-5).
  const ImageObservationModel<BrownCalibration> model(make_frame(FrameKind::local), {});
  const std::vector<double> eo{0, 0, 1000, 0, 0, std::numbers::pi / 2};
  const std::vector<double> cal{0.1, 1e-4, 0, 10, 0, 0, 0, 0};
  const Eigen::Vector2d r =
      residual_of(model, Eigen::Vector2d(0.0051, -0.0100), eo, Eigen::Vector3d(100, 50, 0), cal);
  CHECK(r(0) == Approx(6.25e-6).epsilon(1e-10));
  CHECK(r(1) == Approx(-1.25e-5).epsilon(1e-10));

  // A point behind the camera (above it) is rejected.
  const double* blocks[3] = {eo.data(), nullptr, cal.data()};
  const Eigen::Vector3d above(0, 0, 2000);
  blocks[1] = above.data();
  const Eigen::Vector2d xy(0, 0);
  Eigen::Vector2d unused;
  CHECK_FALSE(model.evaluate(xy.data(), blocks, unused.data(), nullptr));
}

TEST_CASE("image observation: Jacobians equal central differences", "[image_observation]") {
  using alidade::models::test::check_jacobians;
  using alidade::models::test::compare_jacobians;
  const std::vector<double> xy{0.0712, -0.0534};
  // Steps: projection centre and point 0.3 m, angles 1e-5 rad, c 1e-4 m,
  // x0 y0 1e-6 m, k1 k2 k3 1e-2 1 100, p1 p2 1e-5 (Ebner b: 1e-3).
  // Position columns (entries c/H = 5e-5): rounding of the ECEF difference
  // (eps * 6.4e6 m = 1.4e-9 m, i.e. 7e-14 m in the image) / 0.6 m = 1.2e-13,
  // truncation 0.09/6 * c/H^3 = 1e-13; tolerance 1e-12. This resolves the
  // dT/dX0 term of the geocentric model (2.4e-8 m/m).
  // Angle columns (entries ~0.15 m/rad): truncation 1e-10/6 * 0.5 = 1e-11,
  // rounding eps * 0.1 / 2e-5 = 1e-12; tolerance 1e-10.
  // Calibration: linear in c, k, p (rounding < 1e-12), degree 7 in x0, y0
  // with third derivatives < 1e3 (truncation 1e-12/6 * 1e3 = 2e-10);
  // tolerance 1e-9.
  const std::vector<double> eo_steps{0.3, 0.3, 0.3, 1e-5, 1e-5, 1e-5};
  const std::vector<double> point_steps{0.3, 0.3, 0.3};
  const std::vector<double> brown_steps{1e-4, 1e-6, 1e-6, 1e-2, 1, 100, 1e-5, 1e-5};
  std::vector<double> ebner_steps(15, 1e-3);
  ebner_steps[0] = 1e-4;
  ebner_steps[1] = ebner_steps[2] = 1e-6;

  const auto check = [&](const alidade::lsq::ObservationModel& model, const std::vector<double>& eo,
                         const Eigen::Vector3d& point, const std::vector<double>& cal,
                         const std::vector<double>& cal_steps) {
    const auto c = compare_jacobians(model, xy, {eo, {point(0), point(1), point(2)}, cal},
                                     {eo_steps, point_steps, cal_steps});
    INFO("EO analytic\n" << c.analytic[0] << "\nEO numeric\n" << c.numeric[0]);
    CHECK((c.analytic[0] - c.numeric[0]).leftCols<3>().cwiseAbs().maxCoeff() < 1e-12);
    CHECK((c.analytic[0] - c.numeric[0]).rightCols<3>().cwiseAbs().maxCoeff() < 1e-10);
    check_jacobians(c, {1e-10, 1e-12, 1e-9});
  };

  SECTION("geocentric, Brown") {
    const Geodetic centre{41.6 * kDeg, 1.9 * kDeg, 3000.0};
    const Eigen::Vector3d x0 = ecef_from_geodetic(centre);
    const Eigen::Vector3d point = ecef_from_geodetic({41.603 * kDeg, 1.904 * kDeg, 200.0});
    const ImageObservationModel<BrownCalibration> model(make_frame(FrameKind::geocentric), {});
    check(model, {x0(0), x0(1), x0(2), 0.02, -0.015, 1.3}, point, brown_block(), brown_steps);
  }
  SECTION("utm, Brown") {
    const ImageObservationModel<BrownCalibration> model(make_frame(FrameKind::utm), {});
    check(model, {431000.0, 4605000.0, 3000.0, -0.01, 0.03, -2.0},
          Eigen::Vector3d(431400.0, 4604700.0, 250.0), brown_block(), brown_steps);
  }
  SECTION("local, Ebner") {
    const ImageObservationModel<EbnerCalibration> model(make_frame(FrameKind::local),
                                                        EbnerCalibration{0.09});
    check(model, {120.0, -340.0, 3000.0, 0.04, -0.02, 0.7}, Eigen::Vector3d(-200.0, 100.0, 80.0),
          ebner_block(), ebner_steps);
  }
}
