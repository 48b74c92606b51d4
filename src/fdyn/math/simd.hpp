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

}  // namespace fdyn::simd
