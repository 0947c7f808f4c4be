// ObservationRows<T>: one value per residual row of one observation (its
// residuals, sigmas, redundancy numbers, ...), held inline in the record:
// at most kMaxObservationRows rows (x y; X Y Z; roll pitch heading), no heap
// allocation, so that the result records of a block's hundreds of thousands
// of observations are filled and freed without an allocation per value list.
// The interface is the part of std::vector's the pipeline and the reports
// use; more rows than the capacity throw std::length_error.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <initializer_list>
#include <iterator>
#include <stdexcept>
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
    reserve(size_ + 1);
    values_[size_++] = value;
  }
  void resize(std::size_t n, const T& value = T()) {
    reserve(n);
    for (std::size_t k = size_; k < n; ++k) values_[k] = value;
    size_ = n;
  }
  // Only checks: the capacity is fixed.
  void reserve(std::size_t n) const {
    if (n > kMaxObservationRows)
      throw std::length_error("an observation has at most 3 residual rows");
  }
  void clear() { size_ = 0; }

  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  T& operator[](std::size_t k) { return values_[k]; }
  const T& operator[](std::size_t k) const { return values_[k]; }
  T* data() { return values_.data(); }
  const T* data() const { return values_.data(); }
  T* begin() { return values_.data(); }
  T* end() { return values_.data() + size_; }
  const T* begin() const { return values_.data(); }
  const T* end() const { return values_.data() + size_; }
  T& front() { return values_[0]; }
  const T& front() const { return values_[0]; }
  T& back() { return values_[size_ - 1]; }
  const T& back() const { return values_[size_ - 1]; }

  std::vector<T> to_vector() const { return std::vector<T>(begin(), end()); }
  friend bool operator==(const ObservationRows& a, const ObservationRows& b) {
    return std::equal(a.begin(), a.end(), b.begin(), b.end());
  }

 private:
  std::array<T, kMaxObservationRows> values_{};
  std::size_t size_ = 0;
};

}  // namespace alidade::models
