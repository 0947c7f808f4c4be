// A small AdjustmentResult built by hand for the report and plot tests: a
// utm block of two strips of three photos, a boresight of the ICC paper's
// Table 2 (0° 4' 25.57" (2.12"), -0° 1' 52.35" (1.63"), 180° 1' 14.64"
// (1.53")), a lever arm, a heading drift rate, a camera, groups image/gps/imu,
// image and IMU observations, check points (one not intersected) with their
// statistics, tests, a correlation and a rejection. `non_converged` gives the
// variant that stopped without convergence.
#pragma once

#include "alidade/models/pipeline/adjustment_result.hpp"
#include "alidade/models/pipeline/checkpoint_statistics.hpp"
#include "alidade/models/pipeline/last_state_summary.hpp"

#include <numbers>

namespace alidade::test {

inline double rad_from_dms(double d, double m, double s) {
  return (d + m / 60.0 + s / 3600.0) * std::numbers::pi / 180.0;
}
inline double rad_from_arcsec(double s) {
  return rad_from_dms(0, 0, s);
}

inline models::ImageObservation image_of(int photo, int point) {
  models::ImageObservation image;
  image.photo = photo;
  image.point = point;
  return image;
}

inline models::ParameterResult aux(const std::string& name, double value, double sigma) {
  return {name, value,         sigma, models::ParameterState::free,
          true, value / sigma, 0.0,   value};  // given 0
}

inline models::AdjustmentResult hand_built_result() {
  using models::ObservationKind;
  models::AdjustmentResult r;
  r.title = "Hand-built block";
  r.project = "hand.adj";
  r.frame.kind = models::FrameKind::utm;
  r.frame.utm_zone = 31;

  auto& b = r.block;
  b.frame = r.frame;
  b.cameras.emplace_back().id = "rmk";
  b.cameras[0].c = 0.153;
  b.mounts.emplace_back().id = "m1";
  b.mounts[0].camera = 0;
  b.strips.emplace_back().id = "s1";
  b.strips.emplace_back().id = "s2";
  for (int i = 0; i < 6; ++i) {
    models::Photo p;
    p.id = "p" + std::to_string(i + 1);
    p.mount = 0;
    p.strip = i / 3;
    p.t_s = (i < 3) ? 100.0 - i : 200.0 + i;  // strip 1 stored against time order
    p.eo = std::array<double, 6>{
        400000.0 + 500.0 * (i % 3), 4600000.0 + 800.0 * (i / 3), 1500.0, 0, 0, 0};
    b.photos.push_back(p);
    b.imu.emplace_back().photo = i;
    b.gps.emplace_back().photo = i;
  }
  const auto point = [&](const std::string& id, models::PointKind kind, double x, double y) {
    models::Point p;
    p.id = id;
    p.kind = kind;
    if (kind == models::PointKind::tie)
      p.approx = Eigen::Vector3d(x, y, 300);
    else
      p.given = Eigen::Vector3d(x, y, 300);
    b.points.push_back(p);
  };
  point("t1", models::PointKind::tie, 400200, 4600300);
  point("t2", models::PointKind::tie, 400700, 4600500);
  point("c1", models::PointKind::control, 400100, 4600700);
  point("k1", models::PointKind::check, 400900, 4600100);
  point("k2", models::PointKind::check, 400400, 4600900);
  for (int photo = 0; photo < 6; ++photo)
    for (int pt = 0; pt < 3; ++pt) b.images.push_back(image_of(photo, pt));

  r.photos = 6;
  r.points = 5;
  r.image_observations = static_cast<std::int64_t>(b.images.size());
  r.gps_observations = 6;
  r.imu_observations = 6;
  r.control_points = 1;
  r.check_points = 2;

  auto& s = r.summary;
  s.termination = lsq::Termination::converged;
  s.message = "corrections below 1e-4 sigma";
  s.iterations = 3;
  s.log = {{1, 5210.5, 2.31, 12.5, 0, true, 0.02},
           {2, 1080.2, 1.05, 0.31, 1e-4, true, 0.02},
           {3, 1079.9, 1.05, 4e-5, 0, true, 0.01}};
  s.initial_vtpv = 88000;
  s.final_vtpv = 1079.9;
  s.observations = 1100;
  s.unknowns = 120;
  s.redundancy = 980;
  s.sigma0 = 1.0497;
  r.global_test = {1.1019, 0.867, 1.150, true, 980};

  r.groups = {{"image.rmk", 72, 40.5, 1.0, 1.02, {3.6e-6, 3.7e-6}},
              {"gps", 18, 9.1, 1.0, 0.95, {0.051, 0.047, 0.082}},
              {"imu",
               18,
               8.7,
               1.0,
               1.31,
               {rad_from_arcsec(4.5), rad_from_arcsec(5.25), rad_from_arcsec(27.4)}}};

  r.parameters = {
      aux("mount.m1.boresight.omega", rad_from_dms(0, 4, 25.57), rad_from_arcsec(2.12)),
      aux("mount.m1.boresight.phi", -rad_from_dms(0, 1, 52.35), rad_from_arcsec(1.63)),
      aux("mount.m1.boresight.kappa", rad_from_dms(180, 1, 14.64), rad_from_arcsec(1.53)),
      aux("mount.m1.lever.x", 0.065, 0.012),
      aux("mount.m1.lever.y", -0.004, 0.011),
      aux("mount.m1.lever.z", 0.100, 0.015),
      aux("imu_drift.block.rate.heading", rad_from_arcsec(0.05), rad_from_arcsec(0.004)),
      aux("camera.rmk.c", 0.1530125, 0.0000042),
      aux("camera.rmk.x0", 0.0000105, 0.0000031),
      {"camera.rmk.k1", 0, 0, models::ParameterState::fixed, true, 0},
      {"photo.p1.X", 400000.0, 0.05, models::ParameterState::free, false, 0},
  };
  r.correlations = {{"mount.m1.lever.x", "mount.m1.sync", 0.953},
                    {"mount.m1.lever.z", "camera.rmk.c", -0.912}};

  for (int i = 0; i < 6; ++i) {
    models::ObservationResult o;
    o.kind = ObservationKind::imu;
    o.index = i;
    o.photo = b.photos[i].id;
    o.components = {0, 1, 2};
    const double heading = (i == 4 ? 95.0 : 20.0 * (i - 2.5));
    o.residual = {rad_from_arcsec(3.0 * (i - 2)), rad_from_arcsec(-2.0 * (i - 3)),
                  rad_from_arcsec(heading)};
    o.sigma = std::vector<double>(3, rad_from_arcsec(10));
    o.redundancy = {0.5, 0.5, 0.45};
    o.w = {0.3 * (i - 2), -0.2 * (i - 3), i == 4 ? 6.8 : 1.1 * (i - 2.5)};
    o.mdb = std::vector<double>(3, rad_from_arcsec(58.4));
    r.observations.push_back(o);
  }
  models::ObservationResult image;
  image.kind = ObservationKind::image;
  image.index = 7;
  image.photo = "p3";
  image.point = "t2";
  image.components = {0, 1};
  image.residual = {12.5e-6, -1.5e-6};
  image.sigma = {5e-6, 5e-6};
  image.redundancy = {0.62, 0.55};
  image.w = {-4.1, 0.4};
  image.mdb = {26.2e-6, 27.8e-6};
  r.observations.push_back(image);

  r.checkpoints = {{"k1", {0.12, -0.08, 0.21}, 6, ""},
                   {"k2", {-0.05, 0.15, -0.11}, 4, ""},
                   {"k3", Eigen::Vector3d::Zero(), 1, "seen in one photo only"}};
  r.checkpoint_statistics = models::checkpoint_statistics(r);  // as the result assembly does
  r.rejections = {{1, ObservationKind::image, 12, "p5", "t1", 5.9, 3.29}};

  models::TestResult t;
  t.hypothesis = "heading drift rate of the block is zero";
  t.parameters = {"imu_drift.block.rate.heading"};
  t.test = {156.25, 10.89, 1e-12, true, 1, 980};
  models::TestResult f;
  f.hypothesis = "boresight misalignment of mount m1 is zero";
  f.parameters = {"mount.m1.boresight.omega", "mount.m1.boresight.phi", "mount.m1.boresight.kappa"};
  f.test = {2.1e6, 5.46, 0, true, 3, 980};
  r.tests = {t, f};
  return r;
}

inline models::AdjustmentResult non_converged() {
  auto r = hand_built_result();
  r.summary.termination = lsq::Termination::no_convergence;
  r.summary.message = "20 iterations without convergence: v^T P v still changes by 3.1e-2";
  r.last_state = models::summarise_last_state(r);  // as fill_last_state does
  return r;
}

}  // namespace alidade::test
