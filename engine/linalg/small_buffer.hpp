// An array of n trivially copyable values that lives inside its owner when n <= N (no heap
// allocation for the common sizes), on the heap otherwise: the prepared state of MapsAt<Manifold>,
// which every Gaussian holds, so that building and copying a Gaussian allocates little.
#pragma once

#include <algorithm>
#include <cstddef>
#include <memory>
#include <type_traits>

namespace riemlab {

template <class T, std::size_t N>
class SmallBuffer {
  static_assert(std::is_trivially_copyable_v<T>);

 public:
  explicit SmallBuffer(std::size_t n = 0)
      : heap_(n > N ? std::make_unique<T[]>(n) : nullptr), size_(n) {}
  SmallBuffer(const SmallBuffer& other) : SmallBuffer(other.size_) {
    std::copy(other.data(), other.data() + size_, data());
  }
  SmallBuffer(SmallBuffer&& other) noexcept : heap_(std::move(other.heap_)), size_(other.size_) {
    if (!heap_) std::copy(other.inline_, other.inline_ + size_, inline_);
  }
  SmallBuffer& operator=(SmallBuffer&& other) noexcept {
    heap_ = std::move(other.heap_);
    size_ = other.size_;
    if (!heap_) std::copy(other.inline_, other.inline_ + size_, inline_);
    return *this;
  }
  SmallBuffer& operator=(const SmallBuffer& other) {
    if (this != &other) {
      if (other.size_ > N && other.size_ != size_) heap_ = std::make_unique<T[]>(other.size_);
      if (other.size_ <= N) heap_.reset();
      size_ = other.size_;
      std::copy(other.data(), other.data() + size_, data());
    }
    return *this;
  }

  std::size_t size() const { return size_; }
  T* data() { return heap_ ? heap_.get() : inline_; }
  const T* data() const { return heap_ ? heap_.get() : inline_; }
  T& operator[](std::size_t i) { return data()[i]; }
  const T& operator[](std::size_t i) const { return data()[i]; }

 private:
  T inline_[N];
  std::unique_ptr<T[]> heap_;
  std::size_t size_;
};

}  // namespace riemlab
