// Transparent huge pages for the large buffers of an adjustment: advice for
// a buffer before it is first written, and an allocator that gives it to
// every allocation of at least one huge page (2 MiB). Parsing millions of
// records, and the normal-equation caches of a large block, fill more than
// a gigabyte of memory; with 4 KiB pages much of that time goes to page
// faults and TLB misses. Linux only (madvise MADV_HUGEPAGE, honoured when
// /sys/kernel/mm/transparent_hugepage/enabled is "madvise" or "always"); a
// no-op elsewhere and for buffers smaller than a huge page. Only a hint: the
// buffer's contents and behaviour are unchanged.
#pragma once

#include <cstddef>
#include <iterator>
#include <new>
#include <utility>
#include <vector>

namespace alidade::base {

void advise_huge_pages(const void* data, std::size_t bytes);

// malloc / calloc / free for buffers that may be large: an allocation of at
// least 2 MiB starts on a huge-page boundary and is advised before it is
// returned. Memory from large_malloc / large_calloc is released with
// large_free (or std::free) and may be resized with std::realloc.
void* large_malloc(std::size_t bytes);
void* large_calloc(std::size_t count, std::size_t size);
void large_free(void* data);

// std::allocator with large_malloc's policy, for the containers whose size
// grows with the problem (the normal equations' caches, the reduced system).
// resize(n) default-initialises: new elements of a trivial type are left
// unwritten, so that a cache the first assembly fills is first touched
// there, by the threads that own its parts.
template <class T>
struct LargeAllocator {
  static_assert(alignof(T) <= alignof(std::max_align_t), "over-aligned types need operator new");
  using value_type = T;
  LargeAllocator() = default;
  template <class U>
  LargeAllocator(const LargeAllocator<U>&) {}
  T* allocate(std::size_t n) {
    void* data = large_malloc(n * sizeof(T));
    if (data == nullptr) throw std::bad_alloc();
    return static_cast<T*>(data);
  }
  void deallocate(T* data, std::size_t) { large_free(data); }
  template <class U>
  void construct(U* element) {
    ::new (static_cast<void*>(element)) U;
  }
  template <class U, class... Args>
  void construct(U* element, Args&&... args) {
    ::new (static_cast<void*>(element)) U(std::forward<Args>(args)...);
  }
  template <class U>
  bool operator==(const LargeAllocator<U>&) const {
    return true;
  }
  template <class U>
  bool operator!=(const LargeAllocator<U>&) const {
    return false;
  }
};

template <class T>
using LargeVector = std::vector<T, LargeAllocator<T>>;

// For the capacity of a vector that holds nothing yet.
template <class T>
void advise_huge_pages(const std::vector<T>& buffer) {
  advise_huge_pages(buffer.data(), buffer.capacity() * sizeof(T));
}

// vector::reserve into advised memory: the advice is given before the
// elements move in, so that no page of the new buffer is touched first.
template <class T>
void reserve_advised(std::vector<T>& buffer, std::size_t capacity) {
  if (capacity <= buffer.capacity()) return;
  std::vector<T> bigger;
  bigger.reserve(capacity);
  advise_huge_pages(bigger);
  bigger.insert(bigger.end(), std::make_move_iterator(buffer.begin()),
                std::make_move_iterator(buffer.end()));
  buffer.swap(bigger);
}

// push_back that grows the vector geometrically into advised memory.
template <class T>
void push_back_advised(std::vector<T>& buffer, const T& value) {
  if (buffer.size() == buffer.capacity()) {
    reserve_advised(buffer, buffer.capacity() < 1024 ? 1024 : 2 * buffer.capacity());
  }
  buffer.push_back(value);
}

}  // namespace alidade::base
