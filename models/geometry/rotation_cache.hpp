// R(omega, phi, kappa) and its derivatives (rotation.hpp), remembered per
// thread for the photos evaluated last.
//
// The observations of a tie point lie in a few photos, and the next point
// is mostly seen in the same ones, so an assembly or evaluation pass asks
// for the same rotation again and again (about 400 times per photo and
// pass on the aerial blocks of bench/). The cache is direct-mapped, 512
// entries per thread, indexed by the address of the angles; an entry is
// used only when the angles are bit for bit those it was computed from, so
// a cached rotation is the one rotation_opk_and_derivatives would return
// and the cache never changes a result.
#pragma once

#include "alidade/models/geometry/rotation.hpp"

namespace alidade::models {

// `opk_rad` points at (omega, phi, kappa) in a parameter block; the result
// is valid until the calling thread's next call.
const RotationAndDerivatives& cached_rotation_opk_and_derivatives(const double* opk_rad);

}  // namespace alidade::models
