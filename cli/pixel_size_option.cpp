// The `--pixel-size` option (see pixel_size_option.hpp).
#include "alidade/cli/pixel_size_option.hpp"

#include "alidade/io/project/quantity.hpp"
#include "alidade/models/input_error.hpp"

namespace alidade::cli {

double pixel_size_m(const std::string& text) {
  try {
    const double size = io::parse_quantity(text, io::Kind::image, io::Units{}, {});
    if (size > 0) return size;
  } catch (const models::InputError&) {
  }
  throw models::InputError({}, "--pixel-size takes a positive image length, e.g. 4.6um", text);
}

}  // namespace alidade::cli
