// Thread count of OpenMP's default team; see thread_policy.hpp.
#include "lsq/thread_policy.hpp"

#include <omp.h>

namespace alidade::lsq {

void use_threads(int threads) {
  if (threads > 0) omp_set_num_threads(threads);
}

}  // namespace alidade::lsq
