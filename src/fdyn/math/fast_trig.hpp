#pragma once
//! Fast, accurate elementary functions for inner loops (blade elements, wing strips). Pure
//! functions: no state, no allocation.
#include <cmath>

#include "fdyn/math/types.hpp"
#include "fdyn/math/atan_table.hpp"

namespace fdyn {

//! atan2(y, x) to within a few 1e-16 rad of the correctly rounded value (unit test: <= 4.5e-16 against
//! std::atan2 over all quadrants), about 3x cheaper than libm's. Method: fold into the first octant
//! (0 <= z = min/max <= 1), then atan(z) = atan(c) + atan(z'), c = k/8 the nearest eighth,
//! z' = (z - c)/(1 + z c), |z'| <= 1/16, and the alternating Taylor series of atan(z') to z'^11
//! (truncation < |z'|^13/13 < 2e-17), evaluated by Estrin's scheme (short dependency chain).
//! atan2(0, 0) = 0.
inline double atan2_fast(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y);
  const bool swap = ay > ax;
  const double num = swap ? ax : ay, den = swap ? ay : ax;
  if (den == 0.0) return 0.0;
  const double z = num / den;  // [0, 1]
  const double kz = z * 8.0 + 0.5;
  const int k = kz >= 0.0 && kz < 9.0 ? static_cast<int>(kz) : 0;  // NaN/inf input: index 0, result NaN
  const double c = 0.125 * k;
  const double zp = (z - c) / (1.0 + z * c);
  const double w = zp * zp, w2 = w * w;
  const double poly =
      (1.0 - w * (1.0 / 3.0)) + w2 * ((1.0 / 5.0 - w * (1.0 / 7.0)) + w2 * (1.0 / 9.0 - w * (1.0 / 11.0)));
  double a = kAtanEighths[k] + zp * poly;
  if (swap) a = 0.5 * kPi - a;
  if (x < 0.0) a = kPi - a;
  return y < 0.0 ? -a : a;
}

//! sin(a) and cos(a) for the small angles of the inner loops (blade flap angles): for |a| <= 1/4 rad
//! their Taylor series to a^13 and a^14 (truncation < 1e-21 relative) by Horner's scheme, within
//! 2 ulp of std::sin/std::cos (unit test over [-1/4, 1/4]); outside, std::sin and std::cos.
inline void sincos_small(double a, double& s, double& c) {
  constexpr double kSmall = 0.25;
  if (!(std::abs(a) <= kSmall)) {  // (NaN included)
    s = std::sin(a);
    c = std::cos(a);
    return;
  }
  const double w = a * a;
  s = a + a * w *
              (-1.0 / 6.0 +
               w * (1.0 / 120.0 +
                    w * (-1.0 / 5040.0 + w * (1.0 / 362880.0 + w * (-1.0 / 39916800.0 + w * (1.0 / 6227020800.0))))));
  c = 1.0 + w * (-0.5 + w * (1.0 / 24.0 +
                             w * (-1.0 / 720.0 +
                                  w * (1.0 / 40320.0 + w * (-1.0 / 3628800.0 + w * (1.0 / 479001600.0 +
                                                                                    w * (-1.0 / 87178291200.0)))))));
}

}  // namespace fdyn
