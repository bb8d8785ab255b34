// SPDX-License-Identifier: MIT
// Exact text of a float without stdio: the target image must not link newlib's printf (it pulls
// dtoa and a heap), and host and target must print the same characters for the same bits.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>

namespace sams::target {

/// Appends text to a fixed buffer; a full buffer is handed to `flush` (host: stdout, target:
/// semihosting), so a long report needs no large RAM.
class TextSink {
 public:
  using Flush = void (*)(const char* text);
  explicit TextSink(Flush flush) : flush_(flush) {}
  void put(char c) {
    if (used_ + 2 > sizeof buffer_) flush();
    buffer_[used_++] = c;
  }
  void put(const char* s) {
    while (*s != '\0') put(*s++);
  }
  void flush() {
    buffer_[used_] = '\0';
    if (used_ > 0) flush_(buffer_);
    used_ = 0;
  }
  /// Decimal, for indices and counts.
  void put_int(std::int64_t v) {
    if (v < 0) {
      put('-');
      v = -v;
    }
    char digits[20];
    int n = 0;
    do {
      digits[n++] = static_cast<char>('0' + v % 10);
      v /= 10;
    } while (v != 0);
    while (n > 0) put(digits[--n]);
  }
  void put_hex(std::uint32_t v, int digits) {
    for (int i = digits - 1; i >= 0; --i) put("0123456789abcdef"[(v >> (4 * i)) & 0xFu]);
  }
  /// C99 %a style with all 6 fraction digits (0x1.800000p+1), a valid C++ hex-float literal:
  /// equal text means equal bits, and -0, subnormals, inf and NaN (with payload) stay distinct.
  void put_float(float x) {
    const auto bits = std::bit_cast<std::uint32_t>(x);
    const std::uint32_t exponent = (bits >> 23) & 0xFFu;
    const std::uint32_t fraction = bits & 0x7FFFFFu;
    if ((bits >> 31) != 0) put('-');
    if (exponent == 0xFFu) {
      put(fraction == 0 ? "inf" : "nan:0x");
      if (fraction != 0) put_hex(fraction, 6);
      return;
    }
    put(exponent == 0 ? "0x0." : "0x1.");
    put_hex(fraction << 1, 6);  // 23 bits, left-aligned into 24
    put('p');
    const std::int64_t e = exponent == 0 ? (fraction == 0 ? 0 : -126) : static_cast<std::int64_t>(exponent) - 127;
    if (e >= 0) put('+');
    put_int(e);
  }

 private:
  Flush flush_;
  char buffer_[1024]{};
  std::size_t used_ = 0;
};

}  // namespace sams::target
