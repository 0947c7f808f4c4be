// COLMAP interchange against COLMAP itself (Debian's `colmap`; the tests
// that need it are skipped with a message where it is not installed):
//   - the binary reader reads what `colmap model_converter` makes of a text
//     model written by the exporter, value for value, and COLMAP reads the
//     exporter's text model back to the same values;
//   - a simulated block written as a COLMAP model, imported and adjusted with
//     its GPS/IMU and the camera fixed gives the same image residual RMS as
//     the native block (within 0.1 %);
//   - a model bundle-adjusted by `colmap bundle_adjuster` (intrinsics fixed;
//     its errors stored by `colmap point_filtering`), imported and adjusted with the camera fixed
//     reproduces the mean reprojection error COLMAP stored in points3D (within 2 %), with the datum
//     from three weak control points, and with `datum free points=all` as imported (skipped with
//     "needs datum free" while the project parser does not know the record).
#include "alidade/io/formats/colmap_binary.hpp"
#include "alidade/io/formats/colmap_export.hpp"
#include "alidade/io/formats/colmap_import.hpp"
#include "alidade/io/formats/colmap_text.hpp"
#include "alidade/io/project/project_parser.hpp"
#include "alidade/io/project/project_writer.hpp"
#include "alidade/models/input_error.hpp"
#include "alidade/models/pipeline/adjust_block.hpp"
#include "alidade/models/simulation/simulator.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <string>

namespace {

namespace fs = std::filesystem;
using namespace alidade;

constexpr double kPixelM = 5e-6;  // the simulated image sigma: one pixel

bool colmap_installed() {
  return std::system("command -v colmap > /dev/null 2>&1") == 0;
}

fs::path fresh_directory(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("alidade-colmap-test-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void run_colmap(const std::string& arguments) {
  const std::string command = "colmap " + arguments + " > /dev/null 2>&1";
  INFO(command);
  REQUIRE(std::system(command.c_str()) == 0);
}

// Two strips of six photos with GPS and IMU, no lever arm, boresight, drift or
// control, in a local frame at latitude 0, longitude 0 (the frame of an import).
models::SimulatedBlock simulated_block() {
  models::SimulationSpec spec;
  spec.seed = 11;
  spec.frame.kind = models::FrameKind::local;
  spec.area_lat_rad = 0;
  spec.area_lon_rad = 0;
  spec.flights.front().strips = 2;
  spec.flights.front().photos_per_strip = 6;
  spec.control_pattern = models::ControlPattern::none;
  spec.lever_m_camera = spec.lever_given_m_camera = Eigen::Vector3d::Zero();
  spec.image_sigma_m = kPixelM;
  return models::simulate(spec);
}

io::ColmapExportOptions export_options() {
  io::ColmapExportOptions options;
  options.pixel_m = kPixelM;
  options.image_extension = ".tif";
  return options;
}

models::AdjustmentResult adjusted(const models::Block& block) {
  models::AdjustOptions options;
  options.threads = 2;
  models::AdjustmentResult result = models::adjust_block(block, options);
  INFO(result.summary.message);
  REQUIRE(result.summary.converged());
  return result;
}

const models::GroupResult& image_group(const models::AdjustmentResult& result) {
  for (const models::GroupResult& group : result.groups)
    if (group.name.rfind("image", 0) == 0) return group;
  FAIL("no image group");
  return result.groups.front();
}

// The imported model written as a project (as `alidade import colmap` does)
// and parsed back; `datum_free` appends the free-network datum record.
models::Block imported_project(const io::ColmapModel& model, const fs::path& dir, bool datum_free) {
  const io::ColmapImport imported = io::import_colmap(model, kPixelM);
  const fs::path project = dir / "imported.adj";
  {
    std::ofstream out(project);
    io::write_project(imported.block, out);
    if (datum_free) out << "datum free points=all\n";
  }
  return io::parse_project(project);
}

void require_same_values(const io::ColmapModel& a, const io::ColmapModel& b) {
  REQUIRE(a.cameras.size() == b.cameras.size());
  for (size_t i = 0; i < a.cameras.size(); ++i) {
    CHECK(a.cameras[i].model == b.cameras[i].model);
    CHECK(a.cameras[i].params == b.cameras[i].params);
  }
  std::map<std::uint32_t, const io::ColmapImage*> images;
  for (const io::ColmapImage& image : b.images) images[image.id] = &image;
  REQUIRE(a.images.size() == images.size());
  for (const io::ColmapImage& image : a.images) {
    const io::ColmapImage& other = *images.at(image.id);
    CHECK(image.name == other.name);
    CHECK(image.rotation_camera_from_world.coeffs() == other.rotation_camera_from_world.coeffs());
    CHECK(image.translation == other.translation);
    REQUIRE(image.points2d.size() == other.points2d.size());
    for (size_t k = 0; k < image.points2d.size(); ++k) {
      CHECK(image.points2d[k].xy_px == other.points2d[k].xy_px);
      CHECK(image.points2d[k].point3d_id == other.points2d[k].point3d_id);
    }
  }
  std::map<std::int64_t, const io::ColmapPoint3D*> points;
  for (const io::ColmapPoint3D& point : b.points) points[point.id] = &point;
  REQUIRE(a.points.size() == points.size());
  for (const io::ColmapPoint3D& point : a.points) {
    CHECK(point.xyz == points.at(point.id)->xyz);
    CHECK(point.track.size() == points.at(point.id)->track.size());
  }
}

}  // namespace

TEST_CASE("colmap interchange: COLMAP converts the exported model and the readers agree",
          "[colmap]") {
  if (!colmap_installed()) {
    WARN("colmap not installed (Debian package colmap): test skipped");
    return;
  }
  models::SimulatedBlock simulated = simulated_block();
  // A distorted camera (1 % radial at the normalised radius 1), so that the
  // model holds an OPENCV camera with all eight parameters.
  models::Camera& camera = simulated.block.cameras.front();
  camera.k1 = 0.01 / (camera.c * camera.c);
  const io::ColmapModel exported = io::export_colmap(simulated.block, export_options()).model;
  REQUIRE(exported.cameras.front().model == "OPENCV");
  const fs::path dir = fresh_directory("convert");
  fs::create_directories(dir / "txt");
  fs::create_directories(dir / "bin");
  fs::create_directories(dir / "back");
  io::write_colmap_text_model(exported, dir / "txt");
  run_colmap("model_converter --input_path " + (dir / "txt").string() + " --output_path " +
             (dir / "bin").string() + " --output_type BIN");
  run_colmap("model_converter --input_path " + (dir / "bin").string() + " --output_path " +
             (dir / "back").string() + " --output_type TXT");
  const io::ColmapModel text = io::read_colmap_text_model(dir / "txt");
  // Binary: every double is the one of our shortest round-trip text, exactly.
  require_same_values(text, io::read_colmap_binary_model(dir / "bin"));
  // COLMAP's own text writes 17 significant digits, which round-trip exactly too.
  require_same_values(text, io::read_colmap_text_model(dir / "back"));
}

TEST_CASE("colmap interchange: an imported simulated block adjusts like the native one",
          "[colmap]") {
  const models::SimulatedBlock simulated = simulated_block();
  const models::Block& native = simulated.block;
  const fs::path dir = fresh_directory("native");
  fs::create_directories(dir / "txt");
  io::write_colmap_text_model(io::export_colmap(native, export_options()).model, dir / "txt");
  fs::path model_dir = dir / "txt";
  if (colmap_installed()) {  // through COLMAP's binary form where COLMAP is at hand
    fs::create_directories(dir / "bin");
    run_colmap("model_converter --input_path " + model_dir.string() + " --output_path " +
               (dir / "bin").string() + " --output_type BIN");
    model_dir = dir / "bin";
  } else {
    WARN("colmap not installed: the text model is imported instead of COLMAP's binary one");
  }
  models::Block imported = imported_project(io::read_colmap_model(model_dir), dir, false);
  // The user's include of GPS and IMU: the native records, by photo ID.
  std::map<std::string, int> photo;
  for (size_t i = 0; i < imported.photos.size(); ++i) photo[imported.photos[i].id] = int(i);
  for (models::GpsObservation gps : native.gps) {
    gps.photo = photo.at(native.photos[size_t(gps.photo)].id);
    imported.gps.push_back(gps);
  }
  for (models::ImuObservation imu : native.imu) {
    imu.photo = photo.at(native.photos[size_t(imu.photo)].id);
    imported.imu.push_back(imu);
  }
  imported.sigmas.gps_m = native.sigmas.gps_m;
  imported.sigmas.imu_rad = native.sigmas.imu_rad;
  REQUIRE(imported.images.size() == native.images.size());

  const models::AdjustmentResult native_result = adjusted(native);
  const models::AdjustmentResult imported_result = adjusted(imported);
  const models::GroupResult& a = image_group(native_result);
  const models::GroupResult& b = image_group(imported_result);
  INFO("image RMS native " << a.rms[0] << ", " << a.rms[1] << " m; imported " << b.rms[0] << ", "
                           << b.rms[1] << " m");
  // The same observations and weights, converted exactly (pinhole camera):
  // the RMS agree to rounding; the bound is 0.1 %.
  CHECK(b.rms[0] == Approx(a.rms[0]).epsilon(1e-3));
  CHECK(b.rms[1] == Approx(a.rms[1]).epsilon(1e-3));
  CHECK(b.redundancy == Approx(a.redundancy));
}

namespace {

// The simulated block at its true orientation as a COLMAP model with a
// SIMPLE_RADIAL camera (k = -0.005: about 180 px at the format's corners),
// its image points projected by COLMAP's model plus Gaussian noise of 0.7 px,
// and ERROR -1 (so that a stored error is known to be COLMAP's).
io::ColmapModel radial_model() {
  models::SimulatedBlock simulated = simulated_block();
  models::Block& block = simulated.block;
  for (size_t i = 0; i < block.photos.size(); ++i) block.photos[i].eo = simulated.truth.photo_eo[i];
  for (size_t i = 0; i < block.points.size(); ++i)
    block.points[i].approx = simulated.truth.point_m[i];
  io::ColmapModel model = io::export_colmap(block, export_options()).model;
  REQUIRE(model.cameras.size() == 1);
  io::ColmapCamera& camera = model.cameras.front();
  REQUIRE(camera.model == "SIMPLE_PINHOLE");
  camera.model = "SIMPLE_RADIAL";
  camera.params.push_back(-0.005);
  std::mt19937 random(5);
  std::normal_distribution<double> noise_px(0, 0.7);
  for (const io::ColmapPoint3D& point : model.points)
    for (const io::ColmapTrackElement& element : point.track) {
      io::ColmapImage& image = model.images[element.image_id - 1];
      const auto pixel = io::colmap_project(camera, image, point.xyz);
      REQUIRE(pixel);
      image.points2d[element.point2d_index].xy_px =
          *pixel + Eigen::Vector2d(noise_px(random), noise_px(random));
    }
  for (io::ColmapPoint3D& point : model.points) point.error_px = -1;
  return model;
}

// The mean over points of the mean over each track of |residual| in pixels.
double mean_reprojection_error_px(const models::AdjustmentResult& result) {
  std::map<std::string, std::pair<double, int>> per_point;
  for (const models::ObservationResult& o : result.observations) {
    if (o.kind != models::ObservationKind::image) continue;
    auto& [sum, count] = per_point[o.point];
    sum += std::hypot(o.residual[0], o.residual[1]) / kPixelM;
    ++count;
  }
  double sum = 0;
  for (const auto& [point, entry] : per_point) sum += entry.first / entry.second;
  return sum / static_cast<double>(per_point.size());
}

double mean_stored_error_px(const io::ColmapModel& model) {
  double sum = 0;
  for (const io::ColmapPoint3D& point : model.points) {
    REQUIRE(point.error_px >= 0);  // written by COLMAP, not our -1
    sum += point.error_px;
  }
  return sum / static_cast<double>(model.points.size());
}

// The model after `colmap bundle_adjuster` with the intrinsics held fixed.
// COLMAP 3.8's bundle_adjuster leaves ERROR as it was; `point_filtering`
// computes and stores it (with bounds that filter nothing: every point and
// observation is checked to remain).
io::ColmapModel bundle_adjusted_by_colmap(const fs::path& dir) {
  for (const char* name : {"input", "adjusted", "errors"}) fs::create_directories(dir / name);
  const io::ColmapModel input = radial_model();
  io::write_colmap_text_model(input, dir / "input");
  run_colmap("bundle_adjuster --input_path " + (dir / "input").string() + " --output_path " +
             (dir / "adjusted").string() +
             " --BundleAdjustment.refine_focal_length 0 --BundleAdjustment.refine_principal_point 0"
             " --BundleAdjustment.refine_extra_params 0");
  run_colmap("point_filtering --input_path " + (dir / "adjusted").string() + " --output_path " +
             (dir / "errors").string() +
             " --max_reproj_error 1e9 --min_track_len 2 --min_tri_angle 0");
  io::ColmapModel adjusted = io::read_colmap_model(dir / "errors");
  REQUIRE(adjusted.points.size() == input.points.size());
  return adjusted;
}

// Three points far apart held by weak control at COLMAP's coordinates: the
// datum only (1 m is a hundred times the points' precision).
void hold_datum_by_three_points(models::Block& block) {
  std::array<size_t, 3> chosen{0, block.points.size() / 2, block.points.size() - 1};
  for (size_t i : chosen) {
    models::Point& point = block.points[i];
    point.kind = models::PointKind::control;
    point.given = *point.approx;
    point.observed = {true, true, true};
    point.sigma_m = Eigen::Vector3d::Constant(1.0);
  }
}

}  // namespace

TEST_CASE("colmap interchange: the imported model reproduces COLMAP's reprojection error",
          "[colmap]") {
  if (!colmap_installed()) {
    WARN("colmap not installed (Debian package colmap): test skipped");
    return;
  }
  const fs::path dir = fresh_directory("reprojection");
  const io::ColmapModel model = bundle_adjusted_by_colmap(dir);
  const double stored = mean_stored_error_px(model);
  models::Block block = imported_project(model, dir, false);
  hold_datum_by_three_points(block);
  const double alidade = mean_reprojection_error_px(adjusted(block));
  INFO("COLMAP's mean reprojection error " << stored << " px, alidade's " << alidade << " px");
  // The bound: 2 %. The Brown fit of the radial lens misfits by
  // about 1e-3 px, far below it.
  CHECK(alidade == Approx(stored).epsilon(0.02));
}

TEST_CASE("colmap interchange: with the free-network datum as imported", "[colmap]") {
  if (!colmap_installed()) {
    WARN("colmap not installed (Debian package colmap): test skipped");
    return;
  }
  const fs::path dir = fresh_directory("free-network");
  const io::ColmapModel model = bundle_adjusted_by_colmap(dir);
  models::Block block;
  try {
    block = imported_project(model, dir, true);
  } catch (const models::InputError& error) {
    if (std::string(error.what()).find("datum") == std::string::npos) throw;
    WARN("needs datum free (the project parser rejects the record: " << error.what()
                                                                     << "): test skipped");
    return;
  }
  const double stored = mean_stored_error_px(model);
  const double alidade = mean_reprojection_error_px(adjusted(block));
  INFO("COLMAP's mean reprojection error " << stored << " px, alidade's " << alidade << " px");
  CHECK(alidade == Approx(stored).epsilon(0.02));  // the bound, as above
}
