// The `import` sub-command (see import_command.hpp).
#include "alidade/cli/import_command.hpp"
#include "alidade/cli/run_guarded.hpp"
#include "alidade/cli/shared_options.hpp"

#include "alidade/io/files/atomic_file.hpp"
#include "alidade/io/formats/colmap_binary.hpp"
#include "alidade/io/formats/colmap_import.hpp"
#include "alidade/io/project/project_writer.hpp"

#include <fmt/core.h>
#include <fmt/ostream.h>

#include <memory>
#include <string>

namespace alidade::cli {
namespace {

struct ImportColmapArguments {
  std::string sparse_dir;
  std::string out;
  std::string pixel_size = kDefaultPixelSize;
  std::string datum = "free";
};

std::string camera_line(const io::ColmapCamera& colmap, const io::ConvertedCamera& converted) {
  std::string line = fmt::format("camera {} {} {} x {} px: ", colmap.id, colmap.model, colmap.width,
                                 colmap.height);
  if (!converted.fit_px) return line + "no distortion, converted exactly";
  return line + fmt::format("Brown {} fitted over the format, RMS {:.2e} px, largest {:.2e} px",
                            colmap.model == "OPENCV" ? "k1 k2 k3 p1 p2" : "k1 k2 k3",
                            converted.fit_px->rms, converted.fit_px->largest);
}

void write_imported_project(const io::ColmapImport& imported,
                            const ImportColmapArguments& arguments, std::ostream& out) {
  fmt::print(out, "# A COLMAP model imported by `alidade import colmap` from {}\n",
             arguments.sparse_dir);
  fmt::print(out, "# pixel size {}, image sigma one pixel (docs/colmap.md)\n",
             arguments.pixel_size);
  io::write_project(imported.block, out);
  if (arguments.datum == "free") fmt::print(out, "datum free points=all\n");
}

int run_import_colmap(const ImportColmapArguments& arguments) {
  return run_guarded(
      "import colmap",
      [&arguments] {
        const double pixel_m = pixel_size_m(arguments.pixel_size);
        const io::ColmapModel model = io::read_colmap_model(arguments.sparse_dir);
        const io::ColmapImport imported = io::import_colmap(model, pixel_m);
        io::write_file_atomically(arguments.out, [&](std::ostream& out) {
          write_imported_project(imported, arguments, out);
        });
        for (size_t i = 0; i < model.cameras.size(); ++i)
          fmt::print("{}\n", camera_line(model.cameras[i], imported.report.cameras[i]));
        if (imported.report.repeated_measurements > 0)
          fmt::print("{} repeated measurements of a point in one image dropped (the first kept)\n",
                     imported.report.repeated_measurements);
        fmt::print("{} photos, {} points, {} image observations; written to {}\n",
                   imported.block.photos.size(), imported.block.points.size(),
                   imported.block.images.size(), arguments.out);
        return kSuccess;
      },
      kNotSolved);
}

void add_import_colmap(CLI::App& import, Action& action) {
  auto arguments = std::make_shared<ImportColmapArguments>();
  CLI::App* command = import.add_subcommand(
      "colmap", "a COLMAP sparse model (cameras, images, points3D; .txt or .bin) as a project");
  command->add_option("sparse_dir", arguments->sparse_dir, "SPARSE_DIR")->required();
  command->add_option("--out", arguments->out, "the project to write, FILE.adj")->required();
  command
      ->add_option("--pixel-size", arguments->pixel_size,
                   "the side of a pixel, an image length (e.g. 4.6um; plain numbers in mm)")
      ->capture_default_str();
  command
      ->add_option("--datum", arguments->datum,
                   "free: the project holds `datum free points=all`; external: no datum record, "
                   "the datum comes from included GPS, control or a trajectory")
      ->check(CLI::IsMember({"free", "external"}))
      ->capture_default_str();
  command->callback(
      [&action, arguments] { action = [arguments] { return run_import_colmap(*arguments); }; });
}

}  // namespace

void add_import_command(CLI::App& app, Action& action) {
  CLI::App* import = app.add_subcommand("import", "write a project from another format");
  import->require_subcommand(1);
  add_import_colmap(*import, action);
}

}  // namespace alidade::cli
