// Asks the kernel to back a large buffer with transparent huge pages before
// it is first written. Parsing millions of records, and the normal-equation
// caches of a large block, fill more than a gigabyte of fresh memory; with
// 4 KiB pages much of that time goes to page faults and TLB misses. Linux only (madvise
// MADV_HUGEPAGE, honoured when /sys/kernel/mm/transparent_hugepage/enabled is "madvise" or
// "always"); a no-op elsewhere and for buffers smaller than a huge page. Only a hint: the buffer's
// contents and behaviour are unchanged.
#pragma once

#include <cstddef>
#include <iterator>
#include <vector>

namespace alidade::lsq {

void advise_huge_pages(const void* data, std::size_t bytes);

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

// vector::assign(count, value) into advised memory (a fresh buffer when it
// must grow, advised before the values are written).
template <class T>
void assign_advised(std::vector<T>& buffer, std::size_t count, const T& value) {
  if (count > buffer.capacity()) {
    std::vector<T>().swap(buffer);
    buffer.reserve(count);
    advise_huge_pages(buffer);
  }
  buffer.assign(count, value);
}

// push_back that grows the vector geometrically into advised memory.
template <class T>
void push_back_advised(std::vector<T>& buffer, const T& value) {
  if (buffer.size() == buffer.capacity()) {
    reserve_advised(buffer, buffer.capacity() < 1024 ? 1024 : 2 * buffer.capacity());
  }
  buffer.push_back(value);
}

}  // namespace alidade::lsq
