#pragma once
//! Fast formatting of doubles for the output writers (history CSV, report data): exactly printf's
//! "%.<P>g" (C locale), from the shortest round-trip digits of std::to_chars.
//!
//! Why it is exact: let D be the shortest decimal that reads back as v (n significant digits). If
//! n <= P, D is what %.Pg prints (v lies within half an ulp of D, far closer than half a unit in the
//! P-th digit). If n > P, rounding D at P digits gives the same digits as rounding v itself unless a
//! P-digit rounding midpoint M lay between v and D or on D; between is impossible (M would be a
//! shorter or closer round-trip decimal than D), on D means D ends in a lone 5 after the P-th
//! digit: then (ties, where printf rounds v's exact binary value) the library's own formatting is
//! used. Unit test against snprintf over random and constructed tie values.
#include <charconv>
#include <cmath>
#include <cstring>

namespace fdyn {

//! Writes v as printf("%.<precision>g") into out (at least 32 chars; 1 <= precision <= 15) and
//! returns the number of characters.
inline int format_general(double v, int precision, char* out) {
  auto slow = [&] {
    const auto r = std::to_chars(out, out + 32, v, std::chars_format::general, precision);
    return static_cast<int>(r.ptr - out);
  };
  // Subnormals carry fewer than 16 significant digits, so the argument above does not hold for them.
  if (!std::isfinite(v) || precision < 1 || precision > 15 || (v != 0.0 && std::abs(v) < 2.2250738585072014e-308))
    return slow();
  char s[40];
  const auto r = std::to_chars(s, s + sizeof s, v, std::chars_format::scientific);  // shortest: -d.ddde+XX
  const char* p = s;
  const char* end = r.ptr;
  bool neg = false;
  if (*p == '-') neg = true, ++p;
  char dig[20];
  int n = 0;
  for (; p < end && *p != 'e'; ++p)
    if (*p != '.') dig[n++] = *p;
  int x = 0;  // decimal exponent of dig[0]
  const bool xneg = p + 1 < end && p[1] == '-';
  for (const char* q = p + 2; q < end; ++q) x = 10 * x + (*q - '0');
  if (xneg) x = -x;
  if (n > precision) {
    if (n == precision + 1 && dig[precision] == '5') return slow();  // a tie: printf rounds the binary value
    const bool up = dig[precision] >= '5';
    n = precision;
    if (up) {
      int i = n - 1;
      while (i >= 0 && dig[i] == '9') dig[i--] = '0';
      if (i >= 0) {
        ++dig[i];
      } else {  // 9.99..9 -> 10.0..0
        dig[0] = '1';
        for (int k = 1; k < n; ++k) dig[k] = '0';
        ++x;
      }
    }
  }
  while (n > 1 && dig[n - 1] == '0') --n;  // %g drops trailing zeros
  if (n == 1 && dig[0] == '0') x = 0;
  char* o = out;
  if (neg) *o++ = '-';
  if (x < -4 || x >= precision) {  // scientific: d.ddde+XX
    *o++ = dig[0];
    if (n > 1) {
      *o++ = '.';
      std::memcpy(o, dig + 1, static_cast<std::size_t>(n - 1));
      o += n - 1;
    }
    *o++ = 'e';
    *o++ = x < 0 ? '-' : '+';
    const int ax = x < 0 ? -x : x;
    if (ax >= 100) *o++ = static_cast<char>('0' + ax / 100);
    *o++ = static_cast<char>('0' + ax / 10 % 10);
    *o++ = static_cast<char>('0' + ax % 10);
  } else if (x >= 0) {  // ddd.ddd
    for (int k = 0; k <= x; ++k) *o++ = k < n ? dig[k] : '0';
    if (n > x + 1) {
      *o++ = '.';
      std::memcpy(o, dig + x + 1, static_cast<std::size_t>(n - x - 1));
      o += n - x - 1;
    }
  } else {  // 0.000ddd
    *o++ = '0';
    *o++ = '.';
    for (int k = 0; k < -x - 1; ++k) *o++ = '0';
    std::memcpy(o, dig, static_cast<std::size_t>(n));
    o += n;
  }
  return static_cast<int>(o - out);
}

}  // namespace fdyn
