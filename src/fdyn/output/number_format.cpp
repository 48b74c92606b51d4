#include "fdyn/output/number_format.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace fdyn {

namespace {

//! 10^0 .. 10^22: every one exactly representable as a double.
constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                             1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
constexpr int kMaxPow10 = 22;
//! Relative bound of the scaled value's error (one rounding: 2^-53), with a margin of four.
constexpr double kScaleTolerance = 0x1p-51;

//! Rounds m >= 0 (< 2^53) to the nearest integer; false when m is within the scaling error of a
//! half-way point (the exact value's rounding is then not known from m).
bool round_scaled(double m, std::uint64_t& n) {
  const auto whole = static_cast<std::uint64_t>(m);  // floor (m >= 0)
  const double frac = m - static_cast<double>(whole);  // exact (m < 2^53)
  if (std::abs(frac - 0.5) <= m * kScaleTolerance) return false;
  n = whole + (frac > 0.5 ? 1 : 0);
  return true;
}

//! The two-digit strings "00" .. "99", concatenated.
struct DigitPairs {
  char c[200];
};
constexpr DigitPairs make_digit_pairs() {
  DigitPairs t{};
  for (int i = 0; i < 100; ++i) {
    t.c[2 * i] = static_cast<char>('0' + i / 10);
    t.c[2 * i + 1] = static_cast<char>('0' + i % 10);
  }
  return t;
}
constexpr DigitPairs kDigitPairs = make_digit_pairs();

//! The 8 decimal digits of x < 10^8 (zero-padded on the left) to p, two at a time.
void put8(char* p, std::uint32_t x) {
  const std::uint32_t hi = x / 10000, lo = x % 10000;
  std::memcpy(p, kDigitPairs.c + 2 * (hi / 100), 2);
  std::memcpy(p + 2, kDigitPairs.c + 2 * (hi % 100), 2);
  std::memcpy(p + 4, kDigitPairs.c + 2 * (lo / 100), 2);
  std::memcpy(p + 6, kDigitPairs.c + 2 * (lo % 100), 2);
}

//! The 16 decimal digits of n < 10^16 (zero-padded on the left) to p.
void put16(char* p, std::uint64_t n) {
  put8(p, static_cast<std::uint32_t>(n / 100000000u));
  put8(p + 8, static_cast<std::uint32_t>(n % 100000000u));
}

//! Writes the `count` (<= 16) decimal digits of n < 10^count (zero-padded on the left) to p, as
//! 16 bytes (a fixed-size copy; the bytes past the digits are to be overwritten or ignored).
void put_digits(char* p, std::uint64_t n, int count) {
  char t[32] = {};
  put16(t, n);
  std::memcpy(p, t + 16 - count, 16);
}

char* general_fallback(char* buf, double v, int precision) {
  return std::to_chars(buf, buf + kNumberBufferSize, v, std::chars_format::general, precision).ptr;
}

char* fixed_fallback(char* buf, double v, int decimals) {
  const auto r = std::to_chars(buf, buf + kNumberBufferSize, v, std::chars_format::fixed, decimals);
  if (r.ec == std::errc()) return r.ptr;
  // (|v| >= 1e21 with many decimals: does not fit; the shortest exact form instead)
  return std::to_chars(buf, buf + kNumberBufferSize, v).ptr;
}

}  // namespace

char* format_general(char* buf, double v, int precision) {
  const int P = precision;
  if (!std::isfinite(v) || P < 1 || P > 15) return general_fallback(buf, v, P);
  char* p = buf;
  if (std::signbit(v)) *p++ = '-';
  const double a = std::abs(v);
  if (a == 0.0) {
    *p++ = '0';
    return p;
  }
  // Decimal exponent e of a: the estimate from the binary exponent is exact or one too low.
  std::uint64_t bits = 0;
  std::memcpy(&bits, &a, sizeof bits);
  const int biased = static_cast<int>(bits >> 52);  // (sign bit clear)
  if (biased == 0) return general_fallback(buf, v, P);  // subnormal
  // a in [2^b, 2^(b+1)), b = biased - 1023; floor(b log10 2) from 78913 / 2^18 < log10 2 (one low at most).
  int e = ((biased - 1023) * 78913) >> 18;
  double m = 0.0;
  for (int attempt = 0;; ++attempt) {
    const int k = P - 1 - e;
    if (k > kMaxPow10 || k < -kMaxPow10 || attempt > 1) return general_fallback(buf, v, P);
    m = k >= 0 ? a * kPow10[k] : a / kPow10[-k];  // a * 10^k, one rounding
    if (m < kPow10[P]) break;
    ++e;  // (exact test: 10^P is a double and the rounding is monotonic)
  }
  std::uint64_t n = 0;
  if (!round_scaled(m, n)) return general_fallback(buf, v, P);
  int X = e;  // exponent of the value rounded to P digits
  if (n >= static_cast<std::uint64_t>(kPow10[P])) {
    n /= 10;
    ++X;
  }
  // The digits, then room for the fixed-size copies below: pieces of up to 15 characters are
  // copied as 16 bytes (no variable-length copy, which compiles to `rep movsb`, slow to start);
  // the bytes past a piece's end are overwritten or lie past the returned end, within the
  // kNumberBufferSize bytes the caller provides.
  char t[32] = {};
  put16(t, n);
  const char* const d = t + 16 - P;  // the P digits
  int last = P - 1;  // trailing zeros are dropped (%g without '#')
  while (last > 0 && d[last] == '0') --last;
  if (X < -4 || X >= P) {
    *p++ = d[0];
    if (last > 0) {
      *p++ = '.';
      std::memcpy(p, d + 1, 16);
      p += last;
    }
    *p++ = 'e';
    *p++ = X < 0 ? '-' : '+';
    const int ax = X < 0 ? -X : X;
    if (ax >= 100) *p++ = static_cast<char>('0' + ax / 100);
    std::memcpy(p, kDigitPairs.c + 2 * (ax % 100), 2);
    p += 2;
  } else if (X >= 0) {
    std::memcpy(p, d, 16);
    p += X + 1;
    if (last > X) {
      *p++ = '.';
      std::memcpy(p, d + X + 1, 16);
      p += last - X;
    }
  } else {
    *p++ = '0';
    *p++ = '.';
    std::memcpy(p, "0000", 4);  // -X - 1 <= 3 of them
    p += -X - 1;
    std::memcpy(p, d, 16);
    p += last + 1;
  }
  return p;
}

char* format_fixed(char* buf, double v, int decimals) {
  const int D = decimals;
  const double a = std::abs(v);
  // Fast path: the scaled value below 2^53 (integers exact); otherwise the exact library form.
  if (!std::isfinite(v) || D < 0 || D > 15 || !(a * kPow10[D < 0 || D > 15 ? 0 : D] < 0x1p52))
    return fixed_fallback(buf, v, D);
  std::uint64_t n = 0;
  if (!round_scaled(a * kPow10[D], n)) return fixed_fallback(buf, v, D);
  char* p = buf;
  if (std::signbit(v)) *p++ = '-';
  const auto scale = static_cast<std::uint64_t>(kPow10[D]);
  std::uint64_t ip = n / scale;
  const std::uint64_t fp = n % scale;
  char tmp[24];
  int len = 0;
  do {
    tmp[len++] = static_cast<char>('0' + ip % 10);
    ip /= 10;
  } while (ip);
  while (len) *p++ = tmp[--len];
  if (D > 0) {
    *p++ = '.';
    put_digits(p, fp, D);
    p += D;
  }
  return p;
}

void append_general(std::string& out, double v, int precision) {
  char buf[kNumberBufferSize];
  out.append(buf, format_general(buf, v, precision));
}

void append_fixed(std::string& out, double v, int decimals) {
  char buf[kNumberBufferSize];
  out.append(buf, format_fixed(buf, v, decimals));
}

}  // namespace fdyn
