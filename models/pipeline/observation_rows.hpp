// ObservationRows<T>: one value per residual row of one observation (its
// residuals, sigmas, redundancy numbers, ...), held inline in the record up
// to kMaxObservationRows rows (x y; X Y Z; roll pitch heading), so that the
// result records of a block's hundreds of thousands of image, GPS and IMU
// observations are filled and freed without an allocation per value list.
// Longer lists (the calibration prior, one row per carried parameter) move
// to the heap. The interface is the part of std::vector's the pipeline and
// the reports use.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <iterator>
#include <memory>
#include <vector>

namespace alidade::models {

inline constexpr std::size_t kMaxObservationRows = 3;

template <class T>
class ObservationRows {
 public:
  using value_type = T;
  using iterator = T*;
  using const_iterator = const T*;

  ObservationRows() = default;
  ObservationRows(const ObservationRows& other) { assign(other.begin(), other.end()); }
  ObservationRows(ObservationRows&& other) noexcept { take(other); }
  ObservationRows& operator=(const ObservationRows& other) {
    if (this != &other) assign(other.begin(), other.end());
    return *this;
  }
  ObservationRows& operator=(ObservationRows&& other) noexcept {
    if (this != &other) take(other);
    return *this;
  }
  ObservationRows(std::initializer_list<T> values) { assign(values.begin(), values.end()); }
  // Implicit, as the std::vector it replaces is assigned from one.
  ObservationRows(const std::vector<T>& values) { assign(values.begin(), values.end()); }
  template <std::input_iterator Iterator>
  ObservationRows(Iterator first, Iterator last) {
    assign(first, last);
  }
  ObservationRows& operator=(std::initializer_list<T> values) {
    assign(values.begin(), values.end());
    return *this;
  }

  template <std::input_iterator Iterator>
  void assign(Iterator first, Iterator last) {
    clear();
    for (; first != last; ++first) push_back(*first);
  }
  void assign(std::size_t n, const T& value) {
    clear();
    resize(n, value);
  }
  void push_back(const T& value) {
    if (size_ == capacity_) reserve(2 * capacity_);
    data()[size_++] = value;
  }
  void resize(std::size_t n, const T& value = T()) {
    reserve(n);
    for (std::size_t k = size_; k < n; ++k) data()[k] = value;
    size_ = static_cast<std::uint32_t>(n);
  }
  // Room for n rows; beyond the inline ones on the heap, the rows kept.
  void reserve(std::size_t n) {
    if (n <= capacity_) return;
    auto more = std::make_unique<T[]>(n);
    std::copy(begin(), end(), more.get());
    heap_ = std::move(more);
    capacity_ = static_cast<std::uint32_t>(n);
  }
  void clear() { size_ = 0; }

  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  T& operator[](std::size_t k) { return data()[k]; }
  const T& operator[](std::size_t k) const { return data()[k]; }
  T* data() { return heap_ ? heap_.get() : values_.data(); }
  const T* data() const { return heap_ ? heap_.get() : values_.data(); }
  T* begin() { return data(); }
  T* end() { return data() + size_; }
  const T* begin() const { return data(); }
  const T* end() const { return data() + size_; }
  T& front() { return data()[0]; }
  const T& front() const { return data()[0]; }
  T& back() { return data()[size_ - 1]; }
  const T& back() const { return data()[size_ - 1]; }

  std::vector<T> to_vector() const { return std::vector<T>(begin(), end()); }
  friend bool operator==(const ObservationRows& a, const ObservationRows& b) {
    return std::equal(a.begin(), a.end(), b.begin(), b.end());
  }

 private:
  void take(ObservationRows& other) {
    values_ = other.values_;
    heap_ = std::move(other.heap_);
    size_ = other.size_;
    capacity_ = other.capacity_;
    other.size_ = 0;
    other.capacity_ = kMaxObservationRows;
  }

  std::array<T, kMaxObservationRows> values_{};
  std::unique_ptr<T[]> heap_;  // the rows when there are more than the inline ones
  std::uint32_t size_ = 0;
  std::uint32_t capacity_ = kMaxObservationRows;
};

}  // namespace alidade::models
