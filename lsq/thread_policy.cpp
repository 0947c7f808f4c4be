// Thread count of an adjustment; see thread_policy.hpp.
#include "lsq/thread_policy.hpp"

#include <omp.h>

#include <algorithm>

namespace alidade::lsq {

int use_threads(int requested) {
  const int processors = std::max(1, omp_get_num_procs());
  const int threads = requested > 0 ? std::min(requested, processors) : processors;
  omp_set_num_threads(threads);
  return threads;
}

}  // namespace alidade::lsq
