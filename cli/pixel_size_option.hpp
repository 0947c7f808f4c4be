// The `--pixel-size SIZE` of `import colmap` and `export colmap`: the side of
// a (square) pixel, an image length with an optional unit (`4.6um`,
// `0.0046mm`; a plain number is in mm, the project format's image default).
#pragma once

#include <string>

namespace alidade::cli {

inline constexpr const char* kDefaultPixelSize = "1um";

// The size in metres; throws models::InputError naming the option and the
// value when it is not a positive image length.
double pixel_size_m(const std::string& text);

}  // namespace alidade::cli
