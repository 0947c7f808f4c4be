// Tests of io/formats/colmap_import and colmap_export: what the import makes
// of a model written by hand (names, counts, the pixel conversion, the
// errors naming the file and the record), and a noise-free simulated block
// exported with ERROR zero (its observations are exact projections, so
// COLMAP's reprojection through the exported camera and poses must vanish).
#include "alidade/io/formats/colmap_import.hpp"
#include "alidade/io/formats/colmap_export.hpp"
#include "alidade/io/formats/colmap_text.hpp"

#include "alidade/models/input_error.hpp"
#include "alidade/models/simulation/simulator.hpp"

#include <catch2/catch.hpp>

namespace {

using alidade::io::ColmapModel;
using alidade::io::import_colmap;
using alidade::models::InputError;
using Catch::Matchers::Contains;

// Two images of one camera seeing two points; point 7 twice in image 1.
ColmapModel small_model() {
  ColmapModel model;
  model.cameras_file = "sparse/cameras.txt";
  model.images_file = "sparse/images.txt";
  model.points_file = "sparse/points3D.txt";
  model.cameras = alidade::io::parse_colmap_cameras_text("3 PINHOLE 100 80 200 250 50 40\n",
                                                         model.cameras_file);
  model.images = alidade::io::parse_colmap_images_text(
      "1 0 1 0 0 0 0 10 3 flight/IMG_1.JPG\n10 20 7 30 40 -1 11 21 7 50 60 8\n"
      "2 0 1 0 0 -1 0 10 3 flight/IMG_2.JPG\n70 20 7 90 60 8\n",
      model.images_file);
  model.points = alidade::io::parse_colmap_points_text(
      "7 0 0 0 1 2 3 0.5 1 0 2 0\n8 1 1 1 1 2 3 0.5 1 2 2 1\n", model.points_file);
  return model;
}

}  // namespace

TEST_CASE("colmap import: photos, points and observations of a small model", "[colmap]") {
  const auto imported = import_colmap(small_model(), 2e-6);
  const alidade::models::Block& block = imported.block;
  REQUIRE(block.photos.size() == 2);
  CHECK(block.photos[0].id == "flight/IMG_1");  // the name without its extension
  REQUIRE(block.cameras.size() == 1);
  CHECK(block.cameras[0].id == "3");
  CHECK(block.cameras[0].c == Approx(200 * 2e-6));
  REQUIRE(block.points.size() == 2);
  CHECK(block.points[1].id == "8");
  // Five points2D name a point; the second measurement of 7 in image 1 is dropped.
  CHECK(block.images.size() == 4);
  CHECK(imported.report.repeated_measurements == 1);
  // (10, 20) px on a 100 x 80 format: x = (10 - 50) s_x, y = (40 - 20) s_y,
  // s_y = s_x fx / fy = 2 um * 200 / 250.
  const Eigen::Vector2d xy = block.images[0].xy_m;
  CHECK(xy.x() == Approx(-40 * 2e-6));
  CHECK(xy.y() == Approx(20 * 1.6e-6));
  CHECK(block.images[0].sigma_m.y() == Approx(1.6e-6));  // one (non-square) pixel
  CHECK(block.sigmas.image_m.x() == 2e-6);
}

TEST_CASE("colmap import: inconsistent models name the file and the record", "[colmap]") {
  ColmapModel dangling = small_model();
  dangling.images[1].points2d[1].point3d_id = 9;
  CHECK_THROWS_WITH(import_colmap(dangling, 1e-6),
                    Contains("sparse/images.txt") &&
                        Contains("image 2, points2D 1: point3D 9 is not in the points3D file"));
  ColmapModel no_camera = small_model();
  no_camera.images[0].camera_id = 4;
  CHECK_THROWS_WITH(import_colmap(no_camera, 1e-6),
                    Contains("image 1: camera 4 is not in the cameras file"));
  ColmapModel same_name = small_model();
  same_name.images[1].name = "flight/IMG_1.tif";
  CHECK_THROWS_WITH(import_colmap(same_name, 1e-6),
                    Contains("image 2: photo name flight/IMG_1 is that of another image"));
}

TEST_CASE("colmap export: exact observations reproject with ERROR zero", "[colmap]") {
  alidade::models::SimulationSpec spec;
  spec.add_noise = false;
  spec.flights.front().strips = 2;
  spec.flights.front().photos_per_strip = 4;
  alidade::models::SimulatedBlock simulated = alidade::models::simulate(spec);
  alidade::models::Block& block = simulated.block;
  for (size_t i = 0; i < block.photos.size(); ++i) block.photos[i].eo = simulated.truth.photo_eo[i];
  for (size_t i = 0; i < block.points.size(); ++i)
    block.points[i].approx = simulated.truth.point_m[i];
  block.cameras[0] = simulated.truth.camera;
  block.cameras[0].k1 = 0;  // a pinhole camera: exported exactly
  block.cameras[0].k2 = block.cameras[0].k3 = block.cameras[0].p1 = block.cameras[0].p2 = 0;
  alidade::io::ColmapExportOptions options;
  options.pixel_m = 5e-6;
  options.image_extension = ".jpg";
  const auto exported = alidade::io::export_colmap(block, options);
  REQUIRE(exported.model.images.size() == block.photos.size());
  CHECK(exported.model.images[0].name == block.photos[0].id + ".jpg");
  CHECK(exported.model.cameras[0].model == "SIMPLE_PINHOLE");
  REQUIRE(!exported.model.points.empty());
  for (const auto& point : exported.model.points) {
    CHECK(point.track.size() >= 2);
    // Rounding only: coordinates of 1e4 px and a pose at 1e3 m give 1e-8 px.
    CHECK(point.error_px < 1e-6);
  }
}
