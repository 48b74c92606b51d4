// The result files' number formatting (output/number_format.hpp) against the C library's printf
// ("%.<P>g", "%.<D>f", C locale), the definition of the files' format: character for character
// equal on random values over the whole double range, on the values next to every power of ten,
// on decimal half-way points (exact ties and their neighbours) and on the special values.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "fdyn/output/number_format.hpp"

namespace fdyn {
namespace {

std::string printf_general(double v, int p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", p, v);
  return buf;
}
std::string printf_fixed(double v, int d) {
  char buf[400];
  std::snprintf(buf, sizeof buf, "%.*f", d, v);
  return buf;
}
std::string ours_general(double v, int p) {
  char buf[kNumberBufferSize];
  return std::string(buf, format_general(buf, v, p));
}
std::string ours_fixed(double v, int d) {
  char buf[kNumberBufferSize];
  return std::string(buf, format_fixed(buf, v, d));
}

void expect_general(double v) {
  for (int p : {1, 3, 7, 10, 15}) ASSERT_EQ(ours_general(v, p), printf_general(v, p)) << "%." << p << "g of " << v;
}
void expect_fixed(double v) {
  if (!(std::abs(v) < 1e21)) return;
  for (int d : {0, 2, 3, 7, 8}) ASSERT_EQ(ours_fixed(v, d), printf_fixed(v, d)) << "%." << d << "f of " << v;
}

TEST(NumberFormat, SpecialValues) {
  for (double v : {0.0, -0.0, 1.0, -1.0, 0.5, 1e-5, 1e-4, 9.9999999995e-5, 123456789.0, 1234567890.0, 12345678901.0,
                   0.1, 0.125, 2.5, 0.05, 1e21, 1e22, 1e23, 5e-324, std::numeric_limits<double>::min(),
                   std::numeric_limits<double>::max(), 9.9999999995, 99999.99995, 0.00999999999949}) {
    expect_general(v);
    expect_general(-v);
    expect_fixed(v);
    expect_fixed(-v);
  }
  // Too long for the buffer in fixed notation: the shortest exact form, within the buffer.
  EXPECT_EQ(ours_fixed(1e300, 8), "1e+300");
  EXPECT_EQ(ours_fixed(-std::numeric_limits<double>::max(), 15), "-1.7976931348623157e+308");
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(ours_general(inf, 10), printf_general(inf, 10));
  EXPECT_EQ(ours_general(-inf, 10), printf_general(-inf, 10));
}

TEST(NumberFormat, NeighboursOfPowersOfTen) {
  for (int e = -30; e <= 30; ++e) {
    const double p = std::pow(10.0, e);
    double v = p;
    for (int i = 0; i < 4; ++i) v = std::nextafter(v, 0.0);
    for (int i = 0; i < 9; ++i, v = std::nextafter(v, 1e300)) {
      expect_general(v);
      expect_fixed(v);
    }
  }
}

TEST(NumberFormat, HalfWayPoints) {
  // d.ddd...5 x 10^e for 10-digit (and 7-digit) roundings: exact ties where representable, and the
  // doubles next to them (rounded the other way or the same).
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<long long> digits(1000000000LL, 9999999999LL);
  for (int i = 0; i < 20000; ++i) {
    const double base = static_cast<double>(digits(rng)) + 0.5;
    const int e = static_cast<int>(rng() % 24) - 12;
    double v = e >= 0 ? base * std::pow(10.0, e) : base / std::pow(10.0, -e);
    expect_general(v);
    expect_general(std::nextafter(v, 0.0));
    expect_general(std::nextafter(v, 1e300));
    expect_fixed(v);
  }
  for (long long k = 0; k < 4096; ++k) {  // exact binary ties: k / 2^j
    for (int j = 1; j <= 12; ++j) {
      const double v = std::ldexp(static_cast<double>(k), -j);
      expect_general(v);
      expect_fixed(v);
    }
  }
}

TEST(NumberFormat, RandomValuesOverTheRange) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> mant(-1.0, 1.0);
  std::uniform_int_distribution<int> ex(-40, 40);
  for (int i = 0; i < 100000; ++i) {
    const double v = std::ldexp(mant(rng), ex(rng) * 3);
    expect_general(v);
    if (i % 4 == 0) expect_fixed(v);
  }
  for (int i = 0; i < 20000; ++i) {  // arbitrary bit patterns (subnormals, huge values, NaN skipped)
    const std::uint64_t bits = rng();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    if (std::isnan(v)) continue;
    expect_general(v);
    expect_fixed(v);
  }
}

}  // namespace
}  // namespace fdyn
