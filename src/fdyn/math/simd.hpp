#pragma once
//! Two-lane double vectors for inner loops (blade elements), written with the GCC/Clang vector
//! extension so that they compile to SSE2 on every x86-64 (and to NEON or plain scalar code
//! elsewhere) without extra flags. Every operation is the IEEE operation of the scalar code lane by
//! lane (no fused multiply-add: the project builds in ISO mode, -ffp-contract=off), so a kernel that
//! repeats the scalar code's operations in the same order gives bit-identical results.
//! Pure functions, no state.
#include <cmath>
#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "fdyn/math/types.hpp"
#include "fdyn/math/atan_table.hpp"

namespace fdyn::simd {

inline constexpr int kLanes = 2;
using vd = double __attribute__((vector_size(16)));         //!< 2 doubles
using vm = std::int64_t __attribute__((vector_size(16)));   //!< lane masks (all bits set = true)

inline vd load(const double* p) {
  vd v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store(double* p, vd v) { std::memcpy(p, &v, sizeof v); }
inline vd splat(double a) { return vd{a, a}; }
inline vm as_bits(vd v) {
  vm m;
  std::memcpy(&m, &v, sizeof m);
  return m;
}
inline vd as_double(vm m) {
  vd v;
  std::memcpy(&v, &m, sizeof v);
  return v;
}
//! Lane-wise m ? a : b (m from a comparison of vd).
inline vd select(vm m, vd a, vd b) { return as_double((m & as_bits(a)) | (~m & as_bits(b))); }
//! |v|, exactly std::abs (clears the sign bit).
inline vd abs(vd v) { return as_double(as_bits(v) & vm{0x7fffffffffffffffLL, 0x7fffffffffffffffLL}); }
inline bool any(vm m) { return (m[0] | m[1]) != 0; }
//! Correctly rounded square root (the same as std::sqrt).
inline vd sqrt(vd v) {
#if defined(__SSE2__)
  return reinterpret_cast<vd>(_mm_sqrt_pd(reinterpret_cast<__m128d>(v)));
#else
  return vd{std::sqrt(v[0]), std::sqrt(v[1])};
#endif
}

//! atan2 of each lane with exactly the operations of fdyn::atan2_fast (math/fast_trig.hpp), so the
//! result is bit-identical to it (unit test).
inline vd atan2_fast(vd y, vd x) {
  const vd ax = abs(x), ay = abs(y);
  const vm swap = ay > ax;
  const vd num = select(swap, ax, ay), den = select(swap, ay, ax);
  const vm zero = den == splat(0.0);
  const vd z = num / select(zero, splat(1.0), den);  // [0, 1]; 0 where den = 0 (then num = 0 too)
  const vd kz = z * 8.0 + 0.5;
  const auto index = [](double v) { return v >= 0.0 && v < 9.0 ? static_cast<int>(v) : 0; };  // NaN: 0
  const int k0 = index(kz[0]), k1 = index(kz[1]);
  const vd c = vd{0.125 * k0, 0.125 * k1};
  const vd zp = (z - c) / (1.0 + z * c);
  const vd w = zp * zp, w2 = w * w;
  const vd poly =
      (1.0 - w * (1.0 / 3.0)) + w2 * ((1.0 / 5.0 - w * (1.0 / 7.0)) + w2 * (1.0 / 9.0 - w * (1.0 / 11.0)));
  vd a = vd{kAtanEighths[k0], kAtanEighths[k1]} + zp * poly;
  a = select(swap, 0.5 * kPi - a, a);
  a = select(x < 0.0, kPi - a, a);
  a = select(y < 0.0, -a, a);
  return select(zero, splat(0.0), a);
}

}  // namespace fdyn::simd
