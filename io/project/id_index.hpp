// Identifier -> index map for the parser: open addressing with linear
// probing over a flat array, keyed by views into the project texts (which
// outlive the map). Flat storage keeps lookups of millions of `image`
// references to one cache miss in the common case; a 32-bit hash tag per
// slot avoids comparing the text of other identifiers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <utility>
#include <vector>

namespace alidade::io {

class IdIndex {
 public:
  // Makes room for `count` more identifiers without rehashing.
  void reserve(std::size_t count);

  // Inserts id -> value unless id is present; returns the value stored for
  // id and whether it was inserted.
  std::pair<int, bool> insert(std::string_view id, int value);

  // The value stored for id, or -1.
  int find(std::string_view id) const;

  std::size_t size() const { return size_; }

  // The identifiers by their values, for an index whose values are
  // 0 .. size() - 1 (each declared as the next element of a vector).
  std::vector<std::string_view> ids_by_value() const;

 private:
  struct Slot {
    const char* data = nullptr;  // nullptr: empty slot
    std::uint32_t size = 0;
    std::uint32_t tag = 0;
    int value = -1;
  };

  static std::uint64_t hash(std::string_view id);
  void rehash(std::size_t capacity);

  std::vector<Slot> slots_;  // power-of-two size, at most half full
  std::size_t size_ = 0;
};

}  // namespace alidade::io
