#include "alidade/io/project/id_index.hpp"

#include "alidade/base/huge_pages.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#include <functional>

namespace alidade::io {

std::uint64_t IdIndex::hash(std::string_view id) {
  return std::hash<std::string_view>{}(id);
}

void IdIndex::reserve(std::size_t count) {
  const std::size_t wanted = std::bit_ceil(2 * (size_ + count) + 2);
  if (wanted > slots_.size()) rehash(wanted);
}

void IdIndex::rehash(std::size_t capacity) {
  std::vector<Slot> old = std::move(slots_);
  slots_.clear();
  base::reserve_advised(slots_, capacity);
  slots_.resize(capacity);
  const std::size_t mask = capacity - 1;
  for (const Slot& slot : old) {
    if (!slot.data) continue;
    std::size_t at = hash({slot.data, slot.size}) & mask;
    while (slots_[at].data) at = (at + 1) & mask;
    slots_[at] = slot;
  }
}

std::pair<int, bool> IdIndex::insert(std::string_view id, int value) {
  if (2 * (size_ + 1) > slots_.size()) rehash(std::max<std::size_t>(16, 2 * slots_.size()));
  const std::uint64_t h = hash(id);
  const auto tag = static_cast<std::uint32_t>(h >> 32);
  const std::size_t mask = slots_.size() - 1;
  for (std::size_t at = h & mask;; at = (at + 1) & mask) {
    Slot& slot = slots_[at];
    if (!slot.data) {
      slot = {id.data(), static_cast<std::uint32_t>(id.size()), tag, value};
      ++size_;
      return {value, true};
    }
    if (slot.tag == tag && slot.size == id.size() &&
        std::memcmp(slot.data, id.data(), id.size()) == 0) {
      return {slot.value, false};
    }
  }
}

int IdIndex::find(std::string_view id) const {
  if (slots_.empty()) return -1;
  const std::uint64_t h = hash(id);
  const auto tag = static_cast<std::uint32_t>(h >> 32);
  const std::size_t mask = slots_.size() - 1;
  for (std::size_t at = h & mask;; at = (at + 1) & mask) {
    const Slot& slot = slots_[at];
    if (!slot.data) return -1;
    if (slot.tag == tag && slot.size == id.size() &&
        std::memcmp(slot.data, id.data(), id.size()) == 0) {
      return slot.value;
    }
  }
}

std::vector<std::string_view> IdIndex::ids_by_value() const {
  std::vector<std::string_view> ids(size_);
  for (const Slot& slot : slots_) {
    if (slot.data) ids[static_cast<std::size_t>(slot.value)] = {slot.data, slot.size};
  }
  return ids;
}

}  // namespace alidade::io
