// COLMAP's text model: cameras.txt, images.txt and points3D.txt in one
// directory (colmap_model.hpp for the conventions).
//
//   cameras.txt   CAMERA_ID MODEL WIDTH HEIGHT PARAMS...
//   images.txt    IMAGE_ID QW QX QY QZ TX TY TZ CAMERA_ID NAME
//                 and on the next line: X Y POINT3D_ID, repeated (may be empty)
//   points3D.txt  POINT3D_ID X Y Z R G B ERROR (IMAGE_ID POINT2D_IDX)...
//
// Lines starting with '#' and blank lines are skipped, except that the line
// after an image line is always its points2D line (as COLMAP reads it).
// Errors throw models::InputError naming FILE:LINE, the record and the
// offending token: a missing file, a truncated record, a number that is not
// one (NaN and infinity included), a camera model alidade does not convert,
// a parameter count that does not match the model, a name with blanks.
#pragma once

#include "alidade/io/formats/colmap_model.hpp"

#include <filesystem>
#include <string>
#include <string_view>

namespace alidade::io {

// `file` names the source in error messages.
std::vector<ColmapCamera> parse_colmap_cameras_text(std::string_view text, const std::string& file);
std::vector<ColmapImage> parse_colmap_images_text(std::string_view text, const std::string& file);
std::vector<ColmapPoint3D> parse_colmap_points_text(std::string_view text, const std::string& file);

// Reads DIR/cameras.txt, DIR/images.txt and DIR/points3D.txt.
ColmapModel read_colmap_text_model(const std::filesystem::path& directory);

// Writes the three files into `directory` (which must exist), each one
// atomically (io/files/atomic_file.hpp), numbers in their shortest
// round-trip form.
void write_colmap_text_model(const ColmapModel& model, const std::filesystem::path& directory);

}  // namespace alidade::io
