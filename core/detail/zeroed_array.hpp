#pragma once
// A fixed-length array whose fresh storage is zero bytes from calloc. For large lengths glibc maps
// fresh zero pages, so an element costs nothing until it is first written: no initialisation pass
// and no page faults up front. Deliberately 4 KiB pages, not huge_pages.hpp: the cost caches are
// sparse (rows of a whole run's capacity, a fraction in use), and under virtualisation a first
// write into a 2 MiB page zeroed all of it (measured on nav2d: the first search spent two thirds
// of its time in clear_page). The cost caches reserve a whole run's worth of slots when the
// initial roadmap is built; with std::vector that value-initialised ~100 MB there (measured: about
// a third of Baxter's initial roadmap time), here each page is faulted in when a search first
// stores a cost in it.
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <new>
#include <type_traits>
#include <utility>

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
  ~ZeroedArray() { std::free(data_); }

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
    if (n == 0) return nullptr;
    void* p = std::calloc(n, sizeof(T));
    if (!p) throw std::bad_alloc();
    return static_cast<T*>(p);
  }
  T* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace strm::core::detail
