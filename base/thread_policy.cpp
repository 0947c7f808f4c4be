// Thread count of an adjustment; see thread_policy.hpp.
#include "alidade/base/thread_policy.hpp"

#include <omp.h>

#include <algorithm>

// OpenBLAS's thread control, where OpenBLAS is the BLAS loaded.
extern "C" void openblas_set_num_threads(int threads) __attribute__((weak));
extern "C" int blas_thread_shutdown_(void) __attribute__((weak));

namespace alidade::base {

int use_threads(int requested) {
  const int processors = std::max(1, omp_get_num_procs());
  const int threads = requested > 0 ? std::min(requested, processors) : processors;
  omp_set_num_threads(threads);
  return threads;
}

void set_blas_threads(int threads) {
  if (openblas_set_num_threads != nullptr) openblas_set_num_threads(threads);
  if (threads == 1 && blas_thread_shutdown_ != nullptr) blas_thread_shutdown_();
}

}  // namespace alidade::base
