//! Unit tests of the output writers' number formatting (src/fdyn/output/number_format.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include "fdyn/output/number_format.hpp"

namespace fdyn {
namespace {

std::string mine(double v, int p) {
  char b[40];
  return std::string(b, static_cast<std::size_t>(format_general(v, p, b)));
}
std::string printf_g(double v, int p) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", p, v);
  return b;
}

// Reference: the C library's printf "%.Pg" (C locale). Random values over 24 decades, integers,
// exact decimal ties at the rounding digit (P+1 digits ending in 5), subnormals, the largest double,
// carries (9.99..95 -> 10), all precisions 1..15 for special values.
TEST(NumberFormat, EqualsPrintfGeneral) {
  std::uint64_t state = 99;
  auto uni = [&](double a, double b) {
    state ^= state << 13, state ^= state >> 7, state ^= state << 17;
    return a + (b - a) * static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  for (int i = 0; i < 100000; ++i) {
    const double v = uni(-1, 1) * std::pow(10.0, uni(-12, 12));
    ASSERT_EQ(mine(v, 10), printf_g(v, 10)) << v;
    ASSERT_EQ(mine(v, 7), printf_g(v, 7)) << v;
    const double w = std::round(uni(-1e6, 1e6)) / (i % 2 ? 1e3 : 1.0);
    ASSERT_EQ(mine(w, 10), printf_g(w, 10)) << w;
    const double tie = (std::floor(uni(0, 1e10)) * 10 + 5) * std::pow(10.0, std::floor(uni(-12, 12)) - 10);
    ASSERT_EQ(mine(tie, 10), printf_g(tie, 10)) << tie;
    const double tie7 = (std::floor(uni(0, 1e7)) * 10 + 5) * 1e-8;
    ASSERT_EQ(mine(tie7, 7), printf_g(tie7, 7)) << tie7;
  }
  for (double v : {0.0, 1.0, 0.5, 0.1, 2.5, 0.125, 9.9999999995, 9.99999999949, 99999.99999, 1e-5, 1e-4, 1e10,
                   9999999999.5, 123456789012.0, 5e-324, 2.2250738585072014e-308, 1.7976931348623157e308, 1e-300}) {
    for (int p = 1; p <= 15; ++p) {
      ASSERT_EQ(mine(v, p), printf_g(v, p)) << v << " %." << p << "g";
      ASSERT_EQ(mine(-v, p), printf_g(-v, p)) << -v << " %." << p << "g";
    }
  }
  EXPECT_EQ(mine(INFINITY, 10), printf_g(INFINITY, 10));
}

}  // namespace
}  // namespace fdyn
