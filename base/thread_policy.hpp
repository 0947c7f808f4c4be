// Process-wide thread count of an adjustment.
//
// The assembly, the numeric factorisation and the triangular solves run on
// SolverOptions::threads threads. The other parallel loops of lsq (the
// v^T P v of trial values, the cofactors, the reliability of every
// observation, the selected inverse) run on OpenMP's default team, all
// processors unless the process says otherwise.
//
// use_threads(requested) says otherwise, for the executables' --threads:
// it returns the threads to run on, `requested` (0: all processors) but at
// most the processors this process may use (omp_get_num_procs), and makes
// OpenMP's default team that size, so that `--threads 1` leaves the other
// cores free in every phase. More threads than processors gain nothing and
// wait for each other at the factorisation's barriers, so an oversubscribed
// adjustment is slower than one on as many threads as processors
// (measurements in bench/README.md). A library user decides for their own
// process; lsq itself runs on whatever thread count it is given.
//
// set_blas_threads(n) is the thread count of BLAS's own calls (OpenBLAS;
// a no-op with another BLAS). lsq calls BLAS from threads of its own, one
// BLAS thread each, except CHOLMOD's factorisation (--factorization
// cholmod). With n = 1 it also stops OpenBLAS's worker pool: the pthreads
// build of OpenBLAS starts one worker per further core when it loads, and
// after every start and every parallel call its workers wait for work
// spinning (sched_yield) for about 2^28 cycles (0.1 s) before they sleep,
// time the adjustment's own threads lose on a machine with few cores (a
// fifth of the processor time of a one-iteration BAL problem-49 run on 2
// cores, bench/README.md). A later call with n > 1 starts the pool again.
#pragma once

namespace alidade::base {

int use_threads(int requested);
void set_blas_threads(int threads);

}  // namespace alidade::base
