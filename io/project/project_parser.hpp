// Reads an alidade project (docs/project-format.md) into a models::Block in SI
// units, with every reference resolved to an index.
//
// Rules of the format (user-facing: docs/project-format.md):
//  - Units scope: a `units` record changes the default units from its own
//    line to the end of the file it stands in. An included file starts with
//    the defaults in force at its `include` line, and its own `units` records
//    do not reach back into the including file.
//  - `include PATH` is resolved against the directory of the including file
//    (an absolute PATH is taken as is) and is read where it stands; file names
//    in messages are the names so composed. A file that includes itself,
//    directly or through others, is an error, as is nesting deeper than 32.
//  - Records that may appear once: title, frame, sigma, adjust, gps_drift,
//    imu_drift, datum_transfer. Identifiers are unique per kind (camera,
//    mount, strip, photo) and point, control and check share one space.
//    References may name records declared later or in other files.
//  - A project with no records at all is an error.
//
// Every error is a models::InputError naming file:line and the offending
// token; the first error ends the parse, and nothing is written anywhere.
#pragma once

#include "alidade/models/block.hpp"

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace alidade::io {

// Returns the text of the included file named `path` (the including file's
// directory joined with the include argument), or nullopt when it cannot be
// read.
using IncludeReader = std::function<std::optional<std::string>(const std::filesystem::path& path)>;

// Reads the project file `path` and the files it includes. `path` names the
// file in messages as given. With `threads` > 1, long runs of image, point,
// control and check records are read in chunks on that many threads
// (record_runs.hpp); the block and every error are the same as on one.
models::Block parse_project(const std::filesystem::path& path, int threads = 1);

// Reads a project from `text`, named `name` in messages; includes are read
// through `read_include`, and are errors when it is empty.
models::Block parse_project_text(std::string_view text, const std::string& name,
                                 const IncludeReader& read_include = {}, int threads = 1);

}  // namespace alidade::io
