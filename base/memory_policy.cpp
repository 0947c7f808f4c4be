// Allocation policy of the executables; see memory_policy.hpp.
#include "alidade/base/memory_policy.hpp"

#include <cstdlib>  // defines __GLIBC__ where the C library is glibc

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace alidade::base {

bool keep_freed_memory() {
#if defined(__GLIBC__)
  // No allocation gets a mapping of its own, and the heap is never trimmed
  // (mallopt(3): a trim threshold of -1 disables trimming).
  return mallopt(M_MMAP_MAX, 0) == 1 && mallopt(M_TRIM_THRESHOLD, -1) == 1;
#else
  return false;
#endif
}

}  // namespace alidade::base
