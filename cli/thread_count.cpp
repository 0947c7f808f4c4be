// See thread_count.hpp.
#include "alidade/cli/thread_count.hpp"

#include "alidade/base/thread_policy.hpp"

#include <fmt/core.h>

namespace alidade::cli {

int thread_count(const char* command, int requested) {
  const int threads = base::use_threads(requested);
  if (requested > threads)
    fmt::print(stderr, "alidade {}: --threads {} but {} processors: running on {} threads\n",
               command, requested, threads, threads);
  return threads;
}

}  // namespace alidade::cli
