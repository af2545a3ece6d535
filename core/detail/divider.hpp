#pragma once
// Division of 32-bit unsigned integers by a divisor fixed at run time, by one multiplication: the
// product graphs split every product vertex u = v * S + s into (v, s), several times per settled
// vertex, and a hardware division costs tens of cycles where the multiplication costs a few.
#include <cstdint>
#include <stdexcept>

namespace strm::core::detail {

/// n / d and n % d for every 32-bit n, exact: with M = floor((2^64 - 1) / d) + 1, the quotient is
/// the high word of M * n (Lemire, Kaser and Kurz, "Faster remainder by direct computation", 2019:
/// exact whenever d < 2^32 and n < 2^32). d = 1, whose M would be 2^64, is the identity.
class Divider {
 public:
  explicit Divider(std::uint32_t d) : d_(d), m_(d > 1 ? ~std::uint64_t{0} / d + 1 : 0) {
    if (d == 0) throw std::invalid_argument("Divider: division by zero");
  }
  std::uint32_t divisor() const { return d_; }
  std::uint32_t quotient(std::uint32_t n) const {
    if (m_ == 0) [[unlikely]]
      return n;
    return static_cast<std::uint32_t>((static_cast<Wide>(m_) * n) >> 64);
  }
  std::uint32_t remainder(std::uint32_t n) const { return n - quotient(n) * d_; }

 private:
  __extension__ typedef unsigned __int128 Wide;  // GCC and Clang on 64-bit targets
  std::uint32_t d_;
  std::uint64_t m_;
};

}  // namespace strm::core::detail
