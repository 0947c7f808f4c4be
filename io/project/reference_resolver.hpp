// Completes a parsed block once every file has been read: resolves the
// references kept by identifier (mount -> camera, photo -> mount and strip,
// image -> photo and point, gps and imu -> photo) to indices, and fails on
// references to undeclared identifiers; rejects a point measured twice on one
// photo and a second gps or imu observation of one photo; gives a photo
// without mount= the project's only mount; resolves each strip's t0 from its
// photos (first: the earliest t; mean: the mean t) and rejects strips without
// photos; rejects scope=strip drifts in a project without strips. Image
// observations left for it are looked up on ParseState::threads threads,
// the first unresolved one in file order failing as on one.
// Internal to io.
#pragma once

#include "alidade/io/project/parse_state.hpp"

namespace alidade::io {

void resolve_references(ParseState& state);

}  // namespace alidade::io
