// Transparent huge pages for large buffers; see huge_pages.hpp.
#include "alidade/base/huge_pages.hpp"

#include <cstdint>
#include <cstdlib>
#include <cstring>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace alidade::base {
namespace {
constexpr std::size_t kHugePageBytes = std::size_t{1} << 21;
}

void* large_malloc(std::size_t bytes) {
  if (bytes < kHugePageBytes) return std::malloc(bytes);
  const std::size_t rounded = (bytes + kHugePageBytes - 1) & ~(kHugePageBytes - 1);
  void* data = std::aligned_alloc(kHugePageBytes, rounded);
  if (data != nullptr) advise_huge_pages(data, rounded);
  return data;
}

void* large_calloc(std::size_t count, std::size_t size) {
  if (size != 0 && count > SIZE_MAX / size) return nullptr;
  const std::size_t bytes = count * size;
  if (bytes < kHugePageBytes) return std::calloc(count, size);
  void* data = large_malloc(bytes);
  if (data != nullptr) std::memset(data, 0, bytes);
  return data;
}

void large_free(void* data) {
  std::free(data);
}

void advise_huge_pages(const void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHugePage = kHugePageBytes;
  const auto start = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t first = (start + kHugePage - 1) & ~(kHugePage - 1);
  const std::uintptr_t last = (start + bytes) & ~(kHugePage - 1);
  if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

}  // namespace alidade::base
