// Writes a models::Block as an alidade project (docs/project-format.md) that
// parse_project reads back to the same block: every quantity in SI units
// under `units length=m image=m angle=rad time=s`, numbers in their shortest
// round-trip form. Written: title, frame, cameras (Brown or Ebner), mounts,
// strips (t0), photos (mount, strip, t, eo, v where present), tie points
// (approximation where present), control and check points (`-` for an
// unobserved coordinate; control sigmas where given), image, gps and imu
// records (sigmas where given, `-` for an unobserved angle), the group
// sigmas, estimate requests, the drift and datum records where something is
// estimated, and the adjust settings. Source locations are not written.
#pragma once

#include "alidade/models/block.hpp"

#include <ostream>

namespace alidade::io {

void write_project(const models::Block& block, std::ostream& out);

}  // namespace alidade::io
