// SPDX-License-Identifier: MIT
#pragma once
// A fixed-layout view of contiguous memory. The SDK uses its own span rather than
// std::span so that a plugin built as C++17 and one built as C++20 see the same
// layout (pointer, then size) across the plugin boundary.
#include <cstddef>

namespace granula {

template <class T>
struct Span {
  T* data_ = nullptr;
  std::size_t size_ = 0;

  constexpr Span() = default;
  constexpr Span(T* data, std::size_t size) : data_(data), size_(size) {}

  constexpr T* data() const { return data_; }
  constexpr std::size_t size() const { return size_; }
  constexpr bool empty() const { return size_ == 0; }
  constexpr T& operator[](std::size_t i) const { return data_[i]; }
  constexpr T* begin() const { return data_; }
  constexpr T* end() const { return data_ + size_; }
};

}  // namespace granula
