// Carrying a calibration over from a stored result (the `calibration` record
// and `alidade georeference --calibration`; docs/project-format.md).
//
// The groups taken are `camera` (every camera.ID.* parameter: c, x0, y0 and
// the Brown or Ebner coefficients), `mount` (mount.ID.lever.x y z and
// mount.ID.boresight.omega phi kappa) and `sync` (mount.ID.sync). For each
// group taken, every such parameter of the project must be in the stored
// result and every such parameter of the result must be in the project;
// otherwise an InputError names both files and the parameter. The values
// replace the project's given values. With `weighted` the covariance of the
// parameters taken, sigma0^2 Q from the result's auxiliary cofactor matrix
// (zero rows and columns for parameters the calibration held fixed), is kept
// in Block::calibration.
#pragma once

#include "alidade/models/block.hpp"

#include <string>

namespace alidade::io {

struct CalibrationRequest {
  std::string file;  // the stored result.json, as it is opened
  bool camera = true, mount = true, sync = true;
  bool weighted = false;
  models::SourceLocation where;  // the record, or the command-line option
};

// `use=` as written: a comma-separated list of camera, mount, sync.
void set_calibration_groups(const std::string& use, CalibrationRequest& request);

// Applies `request` to `block` (whose file is `project`, for the messages).
void carry_calibration(const CalibrationRequest& request, const std::string& project,
                       models::Block& block);

}  // namespace alidade::io
