// A pointer and a length over caller-owned memory: the core never owns storage
// whose size is only known at run time.
#pragma once

#include <cstddef>

namespace halftruck {

template <typename T>
class Span {
public:
    constexpr Span() = default;
    constexpr Span(T* data, std::size_t size) : data_(data), size_(size) {}
    // Implicit on purpose, as std::span's: an array passes where a span is taken.
    template <std::size_t N>
    // cppcheck-suppress noExplicitConstructor
    constexpr Span(T (&array)[N]) : data_(array), size_(N) {}

    constexpr T* data() const { return data_; }
    constexpr std::size_t size() const { return size_; }
    constexpr bool empty() const { return size_ == 0; }
    constexpr T& operator[](std::size_t i) const { return data_[i]; }
    constexpr T* begin() const { return data_; }
    constexpr T* end() const { return data_ + size_; }

private:
    T* data_ = nullptr;
    std::size_t size_ = 0;
};

}  // namespace halftruck
