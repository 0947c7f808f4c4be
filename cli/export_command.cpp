// The `export` sub-command (see export_command.hpp).
#include "alidade/cli/export_command.hpp"
#include "alidade/cli/run_guarded.hpp"
#include "alidade/cli/shared_options.hpp"

#include "alidade/io/formats/colmap_export.hpp"
#include "alidade/io/formats/colmap_text.hpp"
#include "alidade/io/project/project_parser.hpp"
#include "alidade/io/report/stored_result.hpp"

#include <fmt/core.h>

#include <filesystem>
#include <memory>
#include <string>
#include <unordered_map>

namespace alidade::cli {
namespace {

struct ExportColmapArguments {
  std::string result;
  std::string out;
  std::string project;  // empty: the one result.json names
  std::string pixel_size = kDefaultPixelSize;
  std::vector<std::uint64_t> image_size;  // W, H or empty
  std::string image_extension;
};

// The stored values of the photos, points and cameras in place of the
// project's (looked up by name in one hash map: linear in the result's size).
void apply_result(const io::StoredResult& result, models::Block& block) {
  std::unordered_map<std::string, double> stored;
  stored.reserve(result.names.size());
  for (size_t i = 0; i < result.names.size(); ++i)
    stored.emplace(result.names[i], result.values[i]);
  const auto value = [&stored](const std::string& name) -> std::optional<double> {
    const auto found = stored.find(name);
    if (found == stored.end()) return std::nullopt;
    return found->second;
  };
  for (models::Photo& photo : block.photos) {
    std::array<double, 6> eo{};
    int found = 0;
    for (const char* axis : {"X", "Y", "Z", "omega", "phi", "kappa"})
      if (const auto v = value("photo." + photo.id + "." + axis))
        eo[static_cast<size_t>(found++)] = *v;
    if (found == 6) photo.eo = eo;
  }
  for (models::Point& point : block.points) {
    const auto x = value("point." + point.id + ".X"), y = value("point." + point.id + ".Y"),
               z = value("point." + point.id + ".Z");
    if (x && y && z) point.approx = Eigen::Vector3d(*x, *y, *z);
  }
  for (models::Camera& camera : block.cameras) {
    const std::string prefix = "camera." + camera.id + ".";
    for (auto [name, field] : {std::pair{"c", &camera.c},
                               {"x0", &camera.x0},
                               {"y0", &camera.y0},
                               {"k1", &camera.k1},
                               {"k2", &camera.k2},
                               {"k3", &camera.k3},
                               {"p1", &camera.p1},
                               {"p2", &camera.p2}})
      if (const auto v = value(prefix + name)) *field = *v;
  }
}

models::Block adjusted_block(const ExportColmapArguments& arguments) {
  const io::StoredResult result = io::read_stored_result(arguments.result);
  const std::string project = arguments.project.empty() ? result.project : arguments.project;
  if (project.empty())
    throw models::InputError({arguments.result, 0},
                             "names no project: give it with --project FILE.adj");
  models::Block block = io::parse_project(project);
  if (block.frame.kind != models::FrameKind::local)
    throw models::InputError({project, 0},
                             "export colmap writes blocks in `frame local` only (COLMAP's "
                             "coordinates are Cartesian)");
  apply_result(result, block);
  return block;
}

int run_export_colmap(const ExportColmapArguments& arguments) {
  io::ColmapExport exported;
  const int status = run_guarded("export colmap", [&] {
    io::ColmapExportOptions options;
    options.pixel_m = pixel_size_m(arguments.pixel_size);
    if (!arguments.image_size.empty())
      options.image_size_px = {{arguments.image_size[0], arguments.image_size[1]}};
    options.image_extension = arguments.image_extension;
    exported = io::export_colmap(adjusted_block(arguments), options);
    return kSuccess;
  });
  if (status != kSuccess) return status;
  return run_guarded(
      "export colmap",
      [&] {
        std::filesystem::create_directories(arguments.out);
        io::write_colmap_text_model(exported.model, arguments.out);
        for (size_t i = 0; i < exported.cameras.size(); ++i) {
          const io::ExportedCamera& camera = exported.cameras[i];
          fmt::print("camera {} {} {} x {} px{}\n", camera.camera.id, camera.camera.model,
                     camera.camera.width, camera.camera.height,
                     camera.fit_px ? fmt::format(": OPENCV k1 k2 p1 p2 fitted to the Brown "
                                                 "correction, RMS {:.2e} px, largest {:.2e} px",
                                                 camera.fit_px->rms, camera.fit_px->largest)
                                   : std::string());
        }
        fmt::print("{} images, {} points; written to {}\n", exported.model.images.size(),
                   exported.model.points.size(), arguments.out);
        return kSuccess;
      },
      kNotSolved);
}

void add_export_colmap(CLI::App& export_command, Action& action) {
  auto arguments = std::make_shared<ExportColmapArguments>();
  CLI::App* command = export_command.add_subcommand(
      "colmap", "the adjusted orientations and points as a COLMAP text model");
  command->add_option("result", arguments->result, "RESULT.json of `alidade adjust`")->required();
  command->add_option("--out", arguments->out, "the directory to write (created)")->required();
  command->add_option("--project", arguments->project,
                      "the project (default: the one result.json names)");
  command
      ->add_option("--pixel-size", arguments->pixel_size,
                   "the side of a pixel, an image length (e.g. 4.6um; plain numbers in mm)")
      ->capture_default_str();
  command
      ->add_option("--image-size", arguments->image_size,
                   "W,H in pixels (default: the smallest format holding the observations)")
      ->delimiter(',')
      ->expected(2);
  command->add_option("--image-extension", arguments->image_extension,
                      "appended to the photo IDs to name the images, e.g. .jpg");
  command->callback(
      [&action, arguments] { action = [arguments] { return run_export_colmap(*arguments); }; });
}

}  // namespace

void add_export_command(CLI::App& app, Action& action) {
  CLI::App* command = app.add_subcommand("export", "write an adjusted block in another format");
  command->require_subcommand(1);
  add_export_colmap(*command, action);
}

}  // namespace alidade::cli
