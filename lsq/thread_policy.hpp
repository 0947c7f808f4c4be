// Process-wide thread count of the parallel regions that take none.
//
// The assembly, the numeric factorisation and the triangular solves run on
// SolverOptions::threads threads. The other parallel loops of lsq (the
// v^T P v of trial values, the cofactors, the reliability of every
// observation, the selected inverse) run on OpenMP's default team, all
// hardware threads unless the process says otherwise. use_threads(n) says
// otherwise: n > 0 makes that team n threads, so that `alidade adjust
// --threads 1` leaves the other cores free in every phase; n = 0 keeps the
// default. Called by the executables after they read --threads; a library
// user decides for their own process.
#pragma once

namespace alidade::lsq {

void use_threads(int threads);

}  // namespace alidade::lsq
