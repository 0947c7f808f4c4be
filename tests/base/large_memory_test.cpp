// Large buffers: base::LargeAllocator / large_malloc (huge_pages.hpp) and the
// executables' allocation policy keep_freed_memory (memory_policy.hpp).
// CTest runs each test case in its own process, so the policy set by one
// case does not reach the others.
#include "alidade/base/huge_pages.hpp"
#include "alidade/base/memory_policy.hpp"

#include <sys/resource.h>

#include <catch2/catch.hpp>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

using namespace alidade;

namespace {

constexpr std::size_t kMiB = std::size_t{1} << 20;

long minor_page_faults() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_minflt;
}

// VmFlags of the mapping that holds `address` (/proc/self/smaps), or "" when
// the kernel does not show them.
std::string mapping_flags(const void* address) {
  std::ifstream smaps("/proc/self/smaps");
  const auto target = reinterpret_cast<std::uintptr_t>(address);
  std::string line;
  bool inside = false;
  while (std::getline(smaps, line)) {
    std::uintptr_t begin = 0, end = 0;
    char dash = 0;
    std::istringstream header(line);
    if (header >> std::hex >> begin >> dash >> end && dash == '-') {
      inside = begin <= target && target < end;
    } else if (inside && line.rfind("VmFlags:", 0) == 0) {
      return line;
    }
  }
  return "";
}

// Writes one byte per 4 KiB page: every page is touched.
void touch_pages(char* data, std::size_t bytes) {
  for (std::size_t k = 0; k < bytes; k += 4096) data[k] = static_cast<char>(k);
}

}  // namespace

TEST_CASE("large_malloc aligns and advises allocations of a huge page or more", "[base][memory]") {
  void* large = base::large_malloc(5 * kMiB + 3);
  void* small = base::large_malloc(1000);
  REQUIRE(large != nullptr);
  REQUIRE(small != nullptr);
  CHECK(reinterpret_cast<std::uintptr_t>(large) % (2 * kMiB) == 0);
  CHECK(reinterpret_cast<std::uintptr_t>(small) % alignof(std::max_align_t) == 0);
  std::memset(large, 1, 5 * kMiB + 3);  // the whole request is usable
  const std::string flags = mapping_flags(large);
  if (flags.empty() || std::ifstream("/sys/kernel/mm/transparent_hugepage/enabled").fail()) {
    WARN("this kernel shows no transparent huge pages: the advice is not checked");
  } else {
    INFO(flags);
    CHECK(flags.find(" hg") != std::string::npos);  // madvise(MADV_HUGEPAGE) took
  }
  // std::realloc keeps the contents (CHOLMOD resizes through it).
  void* grown = std::realloc(large, 9 * kMiB);
  REQUIRE(grown != nullptr);
  CHECK(static_cast<unsigned char*>(grown)[5 * kMiB] == 1);
  base::large_free(grown);
  base::large_free(small);
}

TEST_CASE("large_calloc zeroes small and large allocations", "[base][memory]") {
  for (std::size_t count : {std::size_t{10}, std::size_t{3} * kMiB}) {
    auto* data = static_cast<double*>(base::large_calloc(count, sizeof(double)));
    REQUIRE(data != nullptr);
    bool zero = true;
    for (std::size_t k = 0; k < count; ++k) zero = zero && data[k] == 0.0;
    CHECK(zero);
    base::large_free(data);
  }
  CHECK(base::large_calloc(SIZE_MAX / 4, 8) == nullptr);  // count * size overflows
}

TEST_CASE("LargeVector keeps its elements through growth and copies", "[base][memory]") {
  base::LargeVector<int> values(4, 7);
  CHECK(values[3] == 7);
  for (int k = 0; k < 1'000'000; ++k) values.push_back(k);  // grows past 2 MiB
  REQUIRE(values.size() == 1'000'004);
  CHECK(values[4] == 0);
  CHECK(values.back() == 999'999);
  base::LargeVector<int> copy = values;
  CHECK(copy == values);
  copy.assign(3, -1);
  CHECK(copy == base::LargeVector<int>{-1, -1, -1});
}

TEST_CASE("keep_freed_memory reuses freed memory without new page faults", "[base][memory]") {
  REQUIRE(base::keep_freed_memory());
  const std::size_t bytes = 64 * kMiB;
  const std::size_t pages = bytes / 4096;
  long before = minor_page_faults();
  char* fresh = static_cast<char*>(std::malloc(bytes));
  REQUIRE(fresh != nullptr);
  touch_pages(fresh, bytes);
  const long fresh_faults = minor_page_faults() - before;
  std::free(fresh);
  if (fresh_faults < static_cast<long>(pages / 8)) {
    // Transparent huge pages for all memory ("always"): 2 MiB per fault,
    // so fresh and reused memory cannot be told apart by their faults.
    WARN("fresh memory took only " << fresh_faults << " page faults: reuse is not checked");
    return;
  }
  before = minor_page_faults();
  char* reused = static_cast<char*>(std::malloc(bytes));
  REQUIRE(reused != nullptr);
  touch_pages(reused, bytes);
  const long reused_faults = minor_page_faults() - before;
  std::free(reused);
  INFO("fresh: " << fresh_faults << " faults, reused: " << reused_faults << " faults for " << pages
                 << " pages");
  // Memory the process kept needs no fault; a few come from the allocator's
  // own bookkeeping pages. Fresh memory needs one per page.
  CHECK(reused_faults < static_cast<long>(pages / 100));
}
