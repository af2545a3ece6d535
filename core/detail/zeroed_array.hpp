#pragma once
// A fixed-length array whose fresh storage is zero bytes: for large lengths its own mapping of
// fresh zero pages (huge_pages.hpp), so an element costs nothing until it is first written: no
// initialisation pass and no page faults up front. The cost caches reserve a whole run's worth of
// slots when the initial roadmap is built; std::vector would value-initialise ~100 MB there (a
// large share of Baxter's initial roadmap time), here a page is faulted in when a cost is first
// stored in it. Huge pages from 256 KiB up (huge_pages.hpp), as the caches use a dense prefix of
// the array (CostedRoadmap's tiles): under virtualisation a first write into a 4 KiB page is
// costly, and one huge page replaces hundreds of those faults. (A layout that touched a little of
// many far-apart rows would be better served by 4 KiB pages: a huge page zeroes all of itself.)
#include <cstddef>
#include <cstring>
#include <type_traits>
#include <utility>

#include "core/detail/huge_pages.hpp"

namespace strm::core::detail {

/// T must be trivially copyable and valid as all-zero bytes (e.g. a struct of numbers whose
/// default state is 0).
template <class T>
class ZeroedArray {
  static_assert(std::is_trivially_copyable_v<T>);

 public:
  ZeroedArray() = default;
  explicit ZeroedArray(std::size_t n) : data_(allocate(n)), size_(n) {}
  ZeroedArray(const ZeroedArray& o) : data_(allocate(o.size_)), size_(o.size_) {
    if (size_ > 0) std::memcpy(data_, o.data_, size_ * sizeof(T));
  }
  ZeroedArray(ZeroedArray&& o) noexcept
      : data_(std::exchange(o.data_, nullptr)), size_(std::exchange(o.size_, 0)) {}
  ZeroedArray& operator=(ZeroedArray o) noexcept {
    swap(o);
    return *this;
  }
  ~ZeroedArray() { freeZeroed(data_, size_ * sizeof(T)); }

  void swap(ZeroedArray& o) noexcept {
    std::swap(data_, o.data_);
    std::swap(size_, o.size_);
  }
  std::size_t size() const { return size_; }
  T* data() const { return data_; }
  T& operator[](std::size_t i) const { return data_[i]; }
  /// Every element back to zero bytes.
  void clear() {
    if (size_ > 0) std::memset(static_cast<void*>(data_), 0, size_ * sizeof(T));
  }

 private:
  static T* allocate(std::size_t n) {
    return static_cast<T*>(allocateZeroed(n * sizeof(T), alignof(T)));
  }
  T* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace strm::core::detail
