// The worked examples of docs/project-format.md ("Conventions", "Worked examples") and of
// docs/results.md (residuals.csv), read from the docs (worked_example.hpp) and evaluated with
// the observation models: every printed value must be what the program computes, to its last
// printed digit. Where a formula can be written out independently of the code (the rotation
// matrices from their trigonometric entries, the local-level matrix from its columns, the
// Brown correction, the radii of curvature), the test checks the printed values against it
// too; the UTM convergence and scale are printed from GeographicLib's GeoConvert.
#include "alidade/models/geometry/camera.hpp"
#include "alidade/models/geometry/frames.hpp"
#include "alidade/models/geometry/rotation.hpp"
#include "alidade/models/observations/gps_observation.hpp"
#include "alidade/models/observations/image_observation.hpp"
#include "alidade/models/observations/imu_observation.hpp"
#include "models/observations/worked_example.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

using namespace alidade::models;
using alidade::test::check_printed;
using alidade::test::printed_in;
using alidade::test::worked_example;
using Example = std::map<std::string, alidade::test::PrintedValues>;

namespace {

constexpr double kDeg = std::numbers::pi / 180;
constexpr double kMm = 1e-3;
constexpr double kUm = 1e-6;
const std::string kConventions = "docs/project-format.md";
const std::string kResults = "docs/results.md";

Eigen::Vector3d vector3(const std::vector<double>& v) {
  REQUIRE(v.size() == 3);
  return {v[0], v[1], v[2]};
}
std::vector<double> values(const Eigen::VectorXd& v) {
  return {v.data(), v.data() + v.size()};
}

// R(omega, phi, kappa) from its written-out entries (docs: "Collinearity"), not from the code's
// rotation functions.
Eigen::Matrix3d rotation_written_out(double omega, double phi, double kappa) {
  const double so = std::sin(omega), co = std::cos(omega), sp = std::sin(phi), cp = std::cos(phi);
  const double sk = std::sin(kappa), ck = std::cos(kappa);
  Eigen::Matrix3d r;
  r << cp * ck, -cp * sk, sp,                                    //
      co * sk + so * sp * ck, co * ck - so * sp * sk, -so * cp,  //
      so * sk - co * sp * ck, so * ck + co * sp * sk, co * cp;
  return r;
}

// The photo, its ground point and camera of the examples (frame local about 41.6, 1.8, 0).
struct ExamplePhoto {
  std::vector<double> eo;   // X0, Y0, Z0 m, omega, phi, kappa rad
  Eigen::Vector3d point_m;  // X, Y, Z
  double c_m, x0_m, y0_m, k1_per_m2;
  Eigen::Matrix3d r() const { return rotation_opk(Eigen::Vector3d(eo[3], eo[4], eo[5])); }
  std::vector<double> brown(double k1) const { return {c_m, x0_m, y0_m, k1, 0, 0, 0, 0}; }
};

ExamplePhoto example_photo() {
  const Example ex = worked_example(kConventions, "collinearity");
  const auto x0 = printed_in(ex, "(X0, Y0, Z0)", "m");
  const auto opk = printed_in(ex, "(omega, phi, kappa)", "deg", kDeg);
  const auto cxy = printed_in(ex, "(c, x0, y0)", "mm", kMm);
  const double k1 = printed_in(ex, "k1", "mm^-2", 1 / (kMm * kMm)).at(0);
  return {{x0[0], x0[1], x0[2], opk[0], opk[1], opk[2]},
          vector3(printed_in(ex, "(X, Y, Z)", "m")),
          cxy[0],
          cxy[1],
          cxy[2],
          k1};
}

Frame local_frame() {
  Frame f;
  f.kind = FrameKind::local;
  f.origin_lat = 41.6 * kDeg;
  f.origin_lon = 1.8 * kDeg;
  return f;
}

// The computed image point x0 + dx - c ux/uz (m) of the model, measured at `measured_m`.
Eigen::Vector2d computed_image_point(const ExamplePhoto& photo, double k1,
                                     const Eigen::Vector2d& measured_m) {
  const ImageObservationModel<BrownCalibration> model(local_frame(), {});
  const std::vector<double> point(photo.point_m.data(), photo.point_m.data() + 3);
  const std::vector<double> calibration = photo.brown(k1);
  const std::array<const double*, 3> blocks{photo.eo.data(), point.data(), calibration.data()};
  Eigen::Vector2d residual;
  REQUIRE(model.evaluate(measured_m.data(), blocks.data(), residual.data(), nullptr));
  return measured_m + residual;
}

// The GPS model's antenna position f (frame coordinates, m) for the photo and lever arm, all
// other terms zero; `observed_m` is also the model's reference for the utm scale.
Eigen::Vector3d computed_antenna(const Frame& frame, const std::vector<double>& eo,
                                 const Eigen::Vector3d& lever_m,
                                 const Eigen::Vector3d& observed_m) {
  const GpsObservationModel model(frame);
  const std::vector<double> lever(lever_m.data(), lever_m.data() + 3), zero3(3, 0.0), datum(7, 0.0),
      sync(1, 0.0);
  const std::array<const double*, 6> blocks{eo.data(),    lever.data(), zero3.data(),
                                            zero3.data(), datum.data(), sync.data()};
  const std::vector<double> data{observed_m(0), observed_m(1), observed_m(2), 0, 0, 0, 0};
  Eigen::Vector3d residual;
  REQUIRE(model.evaluate(data.data(), blocks.data(), residual.data(), nullptr));
  return observed_m + residual;
}

// The IMU model's roll, pitch, heading (rad) for the photo and boresight, reference position
// `p_ref_m`, no drift.
Eigen::Vector3d computed_rph(const Frame& frame, const std::vector<double>& eo,
                             const Eigen::Vector3d& boresight_rad, const Eigen::Vector3d& p_ref_m) {
  const ImuObservationModel model(frame, {true, true, true});
  const std::vector<double> boresight(boresight_rad.data(), boresight_rad.data() + 3),
      zero3(3, 0.0);
  const std::array<const double*, 4> blocks{eo.data(), boresight.data(), zero3.data(),
                                            zero3.data()};
  const std::vector<double> data{0, 0, 0, 0, p_ref_m(0), p_ref_m(1), p_ref_m(2)};
  Eigen::VectorXd residual(3);
  REQUIRE(model.evaluate(data.data(), blocks.data(), residual.data(), nullptr));
  return residual;  // observed zero: the residual is the computed angle
}

void check_matrix_rows(const Example& ex, const std::string& name, const Eigen::Matrix3d& m) {
  for (int i = 0; i < 3; ++i)
    check_printed(ex, name + " row " + std::to_string(i + 1), values(m.row(i).transpose()));
}

Eigen::Vector3d boresight_of_example() {
  const Example ex = worked_example(kConventions, "lever arm and boresight");
  return vector3(printed_in(ex, "(boresight omega, phi, kappa)", "deg", kDeg));
}
Eigen::Vector3d lever_of_example() {
  const Example ex = worked_example(kConventions, "lever arm and boresight");
  return vector3(printed_in(ex, "(ax, ay, az)", "m"));
}

}  // namespace

TEST_CASE("conventions example: the rotation matrix, camera vector and image point",
          "[conventions_examples]") {
  const Example ex = worked_example(kConventions, "collinearity");
  const ExamplePhoto photo = example_photo();
  const Eigen::Matrix3d r = photo.r();
  const Eigen::Matrix3d r_hand = rotation_written_out(photo.eo[3], photo.eo[4], photo.eo[5]);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const std::string key =
          std::string("r").append(std::to_string(i + 1)).append(std::to_string(j + 1));
      check_printed(ex, key, {r(i, j)});
      check_printed(ex, key, {r_hand(i, j)});
    }
  }
  const Eigen::Vector3d d = photo.point_m - Eigen::Vector3d(photo.eo[0], photo.eo[1], photo.eo[2]);
  check_printed(ex, "(dX, dY, dZ)", values(d), "m");
  const Eigen::Vector3d u = r.transpose() * d;
  check_printed(ex, "ux", {u(0)}, "m");
  check_printed(ex, "uy", {u(1)}, "m");
  check_printed(ex, "uz", {u(2)}, "m");
  // The model's image point (k1 = 0) against the hand formula x0 - c ux/uz, and both printed.
  const Eigen::Vector2d xy = computed_image_point(photo, 0, Eigen::Vector2d::Zero());
  CHECK(xy(0) == Approx(photo.x0_m - photo.c_m * u(0) / u(2)).margin(1e-15));
  CHECK(xy(1) == Approx(photo.y0_m - photo.c_m * u(1) / u(2)).margin(1e-15));
  check_printed(ex, "x", {xy(0)}, "mm", kMm);
  check_printed(ex, "y", {xy(1)}, "mm", kMm);
}

TEST_CASE("conventions example: what Brown k1 does at the image point", "[conventions_examples]") {
  const Example ex = worked_example(kConventions, "brown k1");
  const ExamplePhoto photo = example_photo();
  const Eigen::Vector2d ideal = computed_image_point(photo, 0, Eigen::Vector2d::Zero());
  const Eigen::Vector2d reduced = ideal - Eigen::Vector2d(photo.x0_m, photo.y0_m);
  const double r2 = reduced.squaredNorm();
  check_printed(ex, "(xb, yb)", values(reduced), "mm", kMm);
  check_printed(ex, "r2", {r2}, "mm^2", kMm * kMm);
  BrownCalibration::Block calibration;
  calibration << photo.c_m, photo.x0_m, photo.y0_m, photo.k1_per_m2, 0, 0, 0, 0;
  const Eigen::Vector2d d = BrownCalibration{}.correction(calibration, ideal, nullptr);
  CHECK(d(0) == Approx(reduced(0) * photo.k1_per_m2 * r2).epsilon(1e-12));
  CHECK(d(1) == Approx(reduced(1) * photo.k1_per_m2 * r2).epsilon(1e-12));
  check_printed(ex, "dx", {d(0)}, "um", kUm);
  check_printed(ex, "dy", {d(1)}, "um", kUm);
  // The printed point fits: the model's computed point there is the printed point to its
  // half unit, widened by 1 % for the slope of dx (|k1| 3 r2 ~ 3e-3) between the two.
  const auto printed = printed_in(ex, "(x, y) with k1, the fixed point", "mm", kMm);
  const Eigen::Vector2d fixed(printed[0], printed[1]);
  const Eigen::Vector2d residual = computed_image_point(photo, photo.k1_per_m2, fixed) - fixed;
  CHECK(std::abs(residual(0)) <= 0.5e-4 * kMm * 1.01);
  CHECK(std::abs(residual(1)) <= 0.5e-4 * kMm * 1.01);
  // The two steps of the text: x = ideal + d(x), d first at the ideal point, then at the first
  // step's point.
  const Eigen::Vector2d first = ideal + d;
  check_printed(ex, "(x, y) after the first step", values(first), "mm", kMm);
  const Eigen::Vector2d second = ideal + BrownCalibration{}.correction(calibration, first, nullptr);
  check_printed(ex, "(x, y) with k1, the fixed point", values(second), "mm", kMm);
}

TEST_CASE("conventions example: the GPS antenna from the lever arm, the IMU angles in local",
          "[conventions_examples]") {
  const Example ex = worked_example(kConventions, "lever arm and boresight");
  const ExamplePhoto photo = example_photo();
  const Eigen::Vector3d lever = lever_of_example();
  const Eigen::Vector3d x0(photo.eo[0], photo.eo[1], photo.eo[2]);
  check_printed(ex, "R a", values(photo.r() * lever), "m");
  const Eigen::Vector3d antenna = computed_antenna(local_frame(), photo.eo, lever, x0);
  check_printed(ex, "X_GPS", values(antenna), "m");

  const Eigen::Vector3d bs = boresight_of_example();
  const Eigen::Matrix3d r_mis = rotation_written_out(bs(0), bs(1), bs(2));
  check_matrix_rows(ex, "R_mis", r_mis);
  check_matrix_rows(ex, "R_mis", rotation_opk(bs));
  Eigen::Matrix3d p_ned, d;  // written out as in the docs, not the code's functions
  p_ned << 0, 1, 0, 1, 0, 0, 0, 0, -1;
  d << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  const Eigen::Matrix3d l =
      p_ned * rotation_written_out(photo.eo[3], photo.eo[4], photo.eo[5]) * d * r_mis.transpose();
  check_matrix_rows(ex, "L", l);
  const Eigen::Vector3d rph_hand(std::atan2(l(2, 1), l(2, 2)), std::asin(-l(2, 0)),
                                 std::atan2(l(1, 0), l(0, 0)));
  const Eigen::Vector3d rph = computed_rph(local_frame(), photo.eo, bs, antenna);
  check_printed(ex, "Roll", {rph_hand(0)}, "deg", kDeg);
  check_printed(ex, "Pitch", {rph_hand(1)}, "deg", kDeg);
  check_printed(ex, "Heading", {rph_hand(2)}, "deg", kDeg);
  check_printed(ex, "Roll", {rph(0)}, "deg", kDeg);
  check_printed(ex, "Pitch", {rph(1)}, "deg", kDeg);
  check_printed(ex, "Heading", {rph(2)}, "deg", kDeg);
  const Eigen::Vector3d rph_zero =
      computed_rph(local_frame(), photo.eo, Eigen::Vector3d::Zero(), antenna);
  check_printed(ex, "(Roll, Pitch, Heading), zero boresight", values(rph_zero), "deg", kDeg);
}

TEST_CASE("conventions example: the local-level rotation and lever arm in geocentric",
          "[conventions_examples]") {
  const Example ex = worked_example(kConventions, "geocentric");
  const Example local = worked_example(kConventions, "lever arm and boresight");
  const auto lat_lon = printed_in(ex, "(lat, lon)", "deg", kDeg);
  const Geodetic at{lat_lon[0], lat_lon[1], printed_in(ex, "h", "m").at(0)};
  const double sa = std::sin(at.lat_rad), ca = std::cos(at.lat_rad);
  const double so = std::sin(at.lon_rad), co = std::cos(at.lon_rad);
  Eigen::Matrix3d t_columns;  // e, n, u as the docs write them
  t_columns.col(0) << -so, co, 0;
  t_columns.col(1) << -sa * co, -sa * so, ca;
  t_columns.col(2) << ca * co, ca * so, sa;
  check_matrix_rows(ex, "T", t_columns);
  check_matrix_rows(ex, "T", ecef_from_enu(at.lat_rad, at.lon_rad));

  Frame frame;
  frame.kind = FrameKind::geocentric;
  const ExamplePhoto photo = example_photo();
  const Eigen::Vector3d x0 = ecef_from_geodetic(at);
  const std::vector<double> eo{x0(0), x0(1), x0(2), photo.eo[3], photo.eo[4], photo.eo[5]};
  const Eigen::Vector3d antenna = computed_antenna(frame, eo, lever_of_example(), x0);
  check_printed(ex, "X_GPS - X0", values(antenna - x0), "m");
  // The attitude is relative to local level at the centre: the angles of frame local.
  const Eigen::Vector3d rph = computed_rph(frame, eo, boresight_of_example(), antenna);
  check_printed(local, "Roll", {rph(0)}, "deg", kDeg);
  check_printed(local, "Pitch", {rph(1)}, "deg", kDeg);
  check_printed(local, "Heading", {rph(2)}, "deg", kDeg);
}

TEST_CASE("conventions example: UTM convergence, scale and IMU angles near the zone edge",
          "[conventions_examples]") {
  const Example ex = worked_example(kConventions, "utm");
  const auto lat_lon = printed_in(ex, "(lat, lon)", "deg", kDeg);
  const double h = printed_in(ex, "h", "m").at(0);
  const UtmZone zone{31, true};
  const UtmProjection forward = utm_from_geodetic(zone, lat_lon[0], lat_lon[1]);
  check_printed(ex, "(E, N)", {forward.easting_m, forward.northing_m}, "m");
  check_printed(ex, "gamma", {forward.convergence_rad}, "deg", kDeg);
  check_printed(ex, "k", {forward.scale});
  const auto en = printed_in(ex, "(E, N)", "m");
  const UtmInverse inverse = geodetic_from_utm(zone, en[0], en[1]);
  check_printed(ex, "gamma", {inverse.convergence_rad}, "deg", kDeg);
  check_printed(ex, "k", {inverse.scale});

  // M and N of WGS84 written out, against the code's radii.
  const double a = 6378137.0, f = 1 / 298.257223563, e2 = f * (2 - f);
  const double w = std::sqrt(1 - e2 * std::pow(std::sin(lat_lon[0]), 2));
  const double gaussian_radius = std::sqrt(a * (1 - e2) / (w * w * w) * a / w);
  check_printed(ex, "R", {gaussian_radius}, "m");
  check_printed(ex, "R",
                {std::sqrt(meridian_radius_m(lat_lon[0]) * prime_vertical_radius_m(lat_lon[0]))},
                "m");
  const Eigen::Vector3d p(en[0], en[1], h);
  check_printed(ex, "mu", {utm_lever_arm_scale(zone, p)});
  check_printed(ex, "mu", {inverse.scale * gaussian_radius / (gaussian_radius + h)});

  Frame frame;
  frame.kind = FrameKind::utm;
  frame.utm_zone = 31;
  const ExamplePhoto photo = example_photo();
  const std::vector<double> eo{p(0), p(1), p(2), photo.eo[3], photo.eo[4], photo.eo[5]};
  const Eigen::Vector3d antenna = computed_antenna(frame, eo, lever_of_example(), p);
  const Eigen::Vector3d rph = computed_rph(frame, eo, boresight_of_example(), antenna);
  check_printed(ex, "(Roll, Pitch, Heading)", values(rph), "deg", kDeg);
}

TEST_CASE("conventions example: a GPS and an image residual, computed minus observed",
          "[conventions_examples]") {
  const Example ex = worked_example(kResults, "residuals");
  const ExamplePhoto photo = example_photo();
  const Eigen::Vector3d observed = vector3(printed_in(ex, "observed X_GPS", "m"));
  const Eigen::Vector3d x0(photo.eo[0], photo.eo[1], photo.eo[2]);
  const Eigen::Vector3d antenna =
      computed_antenna(local_frame(), photo.eo, lever_of_example(), observed);
  check_printed(ex, "computed X_GPS", values(antenna), "m");
  check_printed(ex, "v_GPS", values(antenna - observed), "m");

  const auto measured_printed = printed_in(ex, "measured (x, y)", "mm", kMm);
  const Eigen::Vector2d measured(measured_printed[0], measured_printed[1]);
  BrownCalibration::Block calibration;
  calibration << photo.c_m, photo.x0_m, photo.y0_m, photo.k1_per_m2, 0, 0, 0, 0;
  const Eigen::Vector2d d = BrownCalibration{}.correction(calibration, measured, nullptr);
  check_printed(ex, "(dx, dy) at the measured point", values(d), "um", kUm);
  const Eigen::Vector2d computed = computed_image_point(photo, photo.k1_per_m2, measured);
  check_printed(ex, "computed (x, y)", values(computed), "mm", kMm);
  check_printed(ex, "v_image", values(computed - measured), "m");

  // The residuals.csv rows: the same residuals, in the column order of the file.
  const auto rows = alidade::test::worked_example_lines(kResults, "residuals.csv");
  REQUIRE(rows.size() == 6);
  CHECK(rows[0] == "kind,photo,point,component,residual,sigma");
  const std::vector<std::string> prefixes{"gps,p1,,X,", "gps,p1,,Y,", "gps,p1,,Z,",
                                          "image,p1,g1,x,", "image,p1,g1,y,"};
  const std::vector<double> residuals{antenna(0) - observed(0), antenna(1) - observed(1),
                                      antenna(2) - observed(2), computed(0) - measured(0),
                                      computed(1) - measured(1)};
  for (int i = 0; i < 5; ++i) {
    const std::string& row = rows[i + 1];
    INFO(row);
    REQUIRE(row.rfind(prefixes[i], 0) == 0);
    const std::string value = row.substr(prefixes[i].size(), row.rfind(',') - prefixes[i].size());
    CHECK(std::abs(std::stod(value) - residuals[i]) <= alidade::test::half_unit_of(value));
  }
}
