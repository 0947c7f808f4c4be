// COLMAP's binary model: cameras.bin, images.bin and points3D.bin in one
// directory, little-endian (colmap_model.hpp for the conventions):
//
//   cameras.bin   uint64 count, then per camera: uint32 CAMERA_ID,
//                 int32 MODEL_ID, uint64 WIDTH, uint64 HEIGHT, double PARAMS[n]
//                 (n from the model)
//   images.bin    uint64 count, then per image: uint32 IMAGE_ID, double QW QX
//                 QY QZ, double TX TY TZ, uint32 CAMERA_ID, NAME (bytes up to
//                 a NUL), uint64 n, then n times double X Y, uint64 POINT3D_ID
//                 (2^64 - 1: none)
//   points3D.bin  uint64 count, then per point: uint64 POINT3D_ID, double X Y
//                 Z, uint8 R G B, double ERROR, uint64 n, then n times
//                 uint32 IMAGE_ID, uint32 POINT2D_IDX
//
// Errors throw models::InputError naming the file, the record (0-based, with
// its id when read) and the byte offset: a missing file, a file that ends
// inside a record (truncated) or has bytes after the last, a non-finite
// number, a model id alidade does not convert (named when COLMAP defines it).
#pragma once

#include "alidade/io/formats/colmap_model.hpp"

#include <filesystem>
#include <string>
#include <string_view>

namespace alidade::io {

// `file` names the source in error messages.
std::vector<ColmapCamera> parse_colmap_cameras_binary(std::string_view bytes,
                                                      const std::string& file);
std::vector<ColmapImage> parse_colmap_images_binary(std::string_view bytes,
                                                    const std::string& file);
std::vector<ColmapPoint3D> parse_colmap_points_binary(std::string_view bytes,
                                                      const std::string& file);

// Reads DIR/cameras.bin, DIR/images.bin and DIR/points3D.bin.
ColmapModel read_colmap_binary_model(const std::filesystem::path& directory);

// The model in `directory`: the binary files when DIR/cameras.bin exists,
// otherwise the text files.
ColmapModel read_colmap_model(const std::filesystem::path& directory);

}  // namespace alidade::io
