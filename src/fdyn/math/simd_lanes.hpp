#pragma once
//! Double vectors of N lanes (N = 2, 4, 8) for kernels that are compiled once per instruction set:
//! the baseline (SSE2 on x86-64) in an ordinary translation unit and wider ones (AVX2, AVX-512) in
//! translation units of their own compiled with the target flag and chosen at run time
//! (rotor/blade_kernel.hpp). Everything here has internal linkage (an unnamed namespace), so the
//! copies compiled for different instruction sets never meet in the linker (an inline function of
//! external linkage compiled with -mavx2 could otherwise replace the baseline copy everywhere).
//!
//! Every operation is the IEEE operation of the scalar code lane by lane: no fused multiply-add
//! (ISO C++ mode and -ffp-contract=off; no fused intrinsic is called), correctly
//! rounded sqrt and division, and the integer conversions truncate like static_cast<int>. A kernel
//! that repeats the scalar operations in the same order is therefore bit-identical to the scalar
//! code (unit tests). Pure functions, no state.
#include <climits>
#include <cstdint>
#include <cstring>
#include <numbers>

#include "fdyn/math/atan_table.hpp"

#if defined(__AVX2__) || defined(__AVX512F__)
#include <immintrin.h>
#elif defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace fdyn::simd_lanes {
namespace {

//! V<N>::d: N doubles; V<N>::m: lane masks (all bits set = true), as comparisons return them.
template <int N>
struct V;
template <>
struct V<2> {
  using d = double __attribute__((vector_size(16)));
  using m = std::int64_t __attribute__((vector_size(16)));
};
template <>
struct V<4> {
  using d = double __attribute__((vector_size(32)));
  using m = std::int64_t __attribute__((vector_size(32)));
};
template <>
struct V<8> {
  using d = double __attribute__((vector_size(64)));
  using m = std::int64_t __attribute__((vector_size(64)));
};

template <int N>
inline typename V<N>::d load(const double* p) {
  typename V<N>::d v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
template <int N>
inline void store(double* p, typename V<N>::d v) {
  std::memcpy(p, &v, sizeof v);
}
template <int N>
inline typename V<N>::d splat(double a) {
  typename V<N>::d v;
  for (int l = 0; l < N; ++l) v[l] = a;
  return v;
}
//! (a, a + 1, ..., a + N - 1): lane indices.
template <int N>
inline typename V<N>::d iota(double a) {
  typename V<N>::d v;
  for (int l = 0; l < N; ++l) v[l] = a + l;
  return v;
}
//! N lanes made of two halves: a in the lower N/2 lanes, b in the upper (N = 4, 8).
template <int N>
inline typename V<N>::d halves(double a, double b) {
  static_assert(N == 4 || N == 8);
#if defined(__AVX512F__)
  if constexpr (N == 8)
    return reinterpret_cast<typename V<N>::d>(_mm512_insertf64x4(_mm512_set1_pd(a), _mm256_set1_pd(b), 1));
#endif
  const typename V<N / 2>::d lo = splat<N / 2>(a), hi = splat<N / 2>(b);
  if constexpr (N == 8) return __builtin_shufflevector(lo, hi, 0, 1, 2, 3, 4, 5, 6, 7);
  else return __builtin_shufflevector(lo, hi, 0, 1, 2, 3);
}
//! The N/2 lanes of v twice (lower and upper half; N = 4, 8).
template <int N>
inline typename V<N>::d twice(typename V<N / 2>::d v) {
  static_assert(N == 4 || N == 8);
  if constexpr (N == 8) return __builtin_shufflevector(v, v, 0, 1, 2, 3, 0, 1, 2, 3);
  else return __builtin_shufflevector(v, v, 0, 1, 0, 1);
}
//! The lower and the upper N/2 lanes of v (N = 4, 8).
template <int N>
inline typename V<N / 2>::d lower_half(typename V<N>::d v) {
  static_assert(N == 4 || N == 8);
  if constexpr (N == 8) return __builtin_shufflevector(v, v, 0, 1, 2, 3);
  else return __builtin_shufflevector(v, v, 0, 1);
}
template <int N>
inline typename V<N / 2>::d upper_half(typename V<N>::d v) {
  static_assert(N == 4 || N == 8);
  if constexpr (N == 8) return __builtin_shufflevector(v, v, 4, 5, 6, 7);
  else return __builtin_shufflevector(v, v, 2, 3);
}
template <int N>
inline typename V<N>::m as_bits(typename V<N>::d v) {
  typename V<N>::m m;
  std::memcpy(&m, &v, sizeof m);
  return m;
}
template <int N>
inline typename V<N>::d as_double(typename V<N>::m m) {
  typename V<N>::d v;
  std::memcpy(&v, &m, sizeof v);
  return v;
}
//! Lane-wise m ? a : b (m from a comparison, or its complement: every lane all bits set or none).
//! The lane's bits are copied either way, so a blend instruction gives the same result.
template <int N>
inline typename V<N>::d select(typename V<N>::m m, typename V<N>::d a, typename V<N>::d b) {
#if defined(__AVX2__)
  if constexpr (N == 4)
    return reinterpret_cast<typename V<N>::d>(_mm256_blendv_pd(reinterpret_cast<__m256d>(b), reinterpret_cast<__m256d>(a),
                                                               reinterpret_cast<__m256d>(m)));
#endif
  return as_double<N>((m & as_bits<N>(a)) | (~m & as_bits<N>(b)));
}
//! |v| (clears the sign bit, exactly std::abs).
template <int N>
inline typename V<N>::d abs(typename V<N>::d v) {
  return as_double<N>(as_bits<N>(v) & static_cast<std::int64_t>(0x7fffffffffffffffLL));
}
//! Whether any lane is true (m as for select: every lane all bits set or none).
template <int N>
inline bool any(typename V<N>::m m) {
#if defined(__AVX512F__)
  if constexpr (N == 8) return _mm512_test_epi64_mask(reinterpret_cast<__m512i>(m), reinterpret_cast<__m512i>(m)) != 0;
#endif
#if defined(__AVX2__)
  if constexpr (N == 4) return _mm256_movemask_pd(reinterpret_cast<__m256d>(m)) != 0;
#endif
#if defined(__SSE2__)
  if constexpr (N == 2) return _mm_movemask_pd(reinterpret_cast<__m128d>(m)) != 0;
#endif
  std::int64_t a = 0;
  for (int l = 0; l < N; ++l) a |= m[l];
  return a != 0;
}
//! Correctly rounded square root (the same as std::sqrt).
template <int N>
inline typename V<N>::d sqrt(typename V<N>::d v) {
#if defined(__AVX512F__)
  if constexpr (N == 8) return reinterpret_cast<typename V<N>::d>(_mm512_sqrt_pd(reinterpret_cast<__m512d>(v)));
#endif
#if defined(__AVX2__)
  if constexpr (N == 4) return reinterpret_cast<typename V<N>::d>(_mm256_sqrt_pd(reinterpret_cast<__m256d>(v)));
#endif
#if defined(__SSE2__)
  if constexpr (N == 2) return reinterpret_cast<typename V<N>::d>(_mm_sqrt_pd(reinterpret_cast<__m128d>(v)));
#endif
  typename V<N>::d r;
  for (int l = 0; l < N; ++l) r[l] = __builtin_sqrt(v[l]);
  return r;
}
//! static_cast<int>(v) lane by lane, as doubles (exact), and the integers themselves. A lane that
//! is NaN or outside the int range gives INT_MIN, as the AVX2 conversion does (no undefined
//! conversion; callers clamp the index).
template <int N>
inline typename V<N>::d trunc_index(typename V<N>::d v, int* idx) {
#if defined(__AVX512F__)
  if constexpr (N == 8) {
    const __m256i i = _mm512_cvttpd_epi32(reinterpret_cast<__m512d>(v));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(idx), i);
    return reinterpret_cast<typename V<N>::d>(_mm512_cvtepi32_pd(i));
  }
#endif
#if defined(__AVX2__)
  if constexpr (N == 4) {
    const __m128i i = _mm256_cvttpd_epi32(reinterpret_cast<__m256d>(v));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(idx), i);
    return reinterpret_cast<typename V<N>::d>(_mm256_cvtepi32_pd(i));
  }
#endif
  typename V<N>::d r;
  for (int l = 0; l < N; ++l) {
    constexpr double kIntRange = 2147483648.0;  // 2^31
    idx[l] = v[l] > -kIntRange - 1.0 && v[l] < kIntRange ? static_cast<int>(v[l]) : INT_MIN;
    r[l] = idx[l];
  }
  return r;
}
//! table[idx[l]] lane by lane.
template <int N>
inline typename V<N>::d gather(const double* table, const int* idx) {
#if defined(__AVX2__)
  if constexpr (N == 4)
    return reinterpret_cast<typename V<N>::d>(_mm256_mask_i32gather_pd(
        _mm256_setzero_pd(), table, _mm_loadu_si128(reinterpret_cast<const __m128i*>(idx)),
        _mm256_castsi256_pd(_mm256_set1_epi64x(-1)), 8));
#endif
  typename V<N>::d r;
  for (int l = 0; l < N; ++l) r[l] = table[idx[l]];
  return r;
}

//! Four consecutive table entries per lane, transposed: out[f][l] = table[base[l] + f] for f = 0..3
//! (the same values as four gathers, read as one row per lane).
template <int N>
inline void gather_rows4(const double* table, const int* base, typename V<N>::d out[4]) {
#if defined(__AVX512F__)
  if constexpr (N == 8) {
    // Two rows per register (lanes 0|2, 1|3, 4|6, 5|7 as 256-bit halves), interleaved pairwise:
    // t0 = (R00 R10 | R02 R12 | R20 R30 | R22 R32), t2 the same of lanes 4..7 (Rlf: lane l, entry f);
    // then the 128-bit pieces 0, 2 (entries 0, 1) or 1, 3 (entries 2, 3) of t0 and of t2.
    auto pair = [&](int lo, int hi) {
      return _mm512_insertf64x4(_mm512_zextpd256_pd512(_mm256_loadu_pd(table + base[lo])), _mm256_loadu_pd(table + base[hi]), 1);
    };
    const __m512d r0 = pair(0, 2), r1 = pair(1, 3), r2 = pair(4, 6), r3 = pair(5, 7);
    const __m512d t0 = _mm512_unpacklo_pd(r0, r1), t1 = _mm512_unpackhi_pd(r0, r1), t2 = _mm512_unpacklo_pd(r2, r3),
                  t3 = _mm512_unpackhi_pd(r2, r3);
    out[0] = reinterpret_cast<typename V<N>::d>(_mm512_shuffle_f64x2(t0, t2, 0x88));
    out[1] = reinterpret_cast<typename V<N>::d>(_mm512_shuffle_f64x2(t1, t3, 0x88));
    out[2] = reinterpret_cast<typename V<N>::d>(_mm512_shuffle_f64x2(t0, t2, 0xdd));
    out[3] = reinterpret_cast<typename V<N>::d>(_mm512_shuffle_f64x2(t1, t3, 0xdd));
    return;
  }
#endif
#if defined(__AVX2__)
  if constexpr (N == 4) {
    const __m256d r0 = _mm256_loadu_pd(table + base[0]), r1 = _mm256_loadu_pd(table + base[1]),
                  r2 = _mm256_loadu_pd(table + base[2]), r3 = _mm256_loadu_pd(table + base[3]);
    const __m256d t0 = _mm256_unpacklo_pd(r0, r1), t1 = _mm256_unpackhi_pd(r0, r1), t2 = _mm256_unpacklo_pd(r2, r3),
                  t3 = _mm256_unpackhi_pd(r2, r3);
    out[0] = reinterpret_cast<typename V<N>::d>(_mm256_permute2f128_pd(t0, t2, 0x20));
    out[1] = reinterpret_cast<typename V<N>::d>(_mm256_permute2f128_pd(t1, t3, 0x20));
    out[2] = reinterpret_cast<typename V<N>::d>(_mm256_permute2f128_pd(t0, t2, 0x31));
    out[3] = reinterpret_cast<typename V<N>::d>(_mm256_permute2f128_pd(t1, t3, 0x31));
    return;
  }
#endif
#if defined(__SSE2__)
  if constexpr (N == 2) {
    const __m128d a0 = _mm_loadu_pd(table + base[0]), a1 = _mm_loadu_pd(table + base[1]),
                  b0 = _mm_loadu_pd(table + base[0] + 2), b1 = _mm_loadu_pd(table + base[1] + 2);
    out[0] = reinterpret_cast<typename V<N>::d>(_mm_unpacklo_pd(a0, a1));
    out[1] = reinterpret_cast<typename V<N>::d>(_mm_unpackhi_pd(a0, a1));
    out[2] = reinterpret_cast<typename V<N>::d>(_mm_unpacklo_pd(b0, b1));
    out[3] = reinterpret_cast<typename V<N>::d>(_mm_unpackhi_pd(b0, b1));
    return;
  }
#endif
  for (int f = 0; f < 4; ++f)
    for (int l = 0; l < N; ++l) out[f][l] = table[base[l] + f];
}

//! kAtanEighths[k[l]] lane by lane (k in 0..8): a gather, or with AVX-512 a permute of the first
//! eight entries and a blend of the ninth (the same values).
template <int N>
inline typename V<N>::d atan_eighths(const int* k) {
#if defined(__AVX512F__)
  if constexpr (N == 8) {
    const __m512i i = _mm512_cvtepi32_epi64(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(k)));
    const __m512d first = _mm512_permutexvar_pd(i, _mm512_loadu_pd(kAtanEighths));
    const __mmask8 last = _mm512_cmpeq_epi64_mask(i, _mm512_set1_epi64(8));
    return reinterpret_cast<typename V<N>::d>(_mm512_mask_blend_pd(last, first, _mm512_set1_pd(kAtanEighths[8])));
  }
#endif
  return gather<N>(kAtanEighths, k);
}

//! atan2 of each lane with exactly the operations of fdyn::atan2_fast (math/fast_trig.hpp), so the
//! result is bit-identical to it (unit test).
template <int N>
inline typename V<N>::d atan2_fast(typename V<N>::d y, typename V<N>::d x) {
  using vd = typename V<N>::d;
  using vm = typename V<N>::m;
  const vd ax = abs<N>(x), ay = abs<N>(y);
  const vm swap = ay > ax;
  const vd num = select<N>(swap, ax, ay), den = select<N>(swap, ay, ax);
  const vm zero = den == 0.0;
  const vd z = num / select<N>(zero, splat<N>(1.0), den);  // [0, 1]; 0 where den = 0 (then num = 0 too)
  int k[N];
  vd kz = z * 8.0 + 0.5;
  kz = select<N>((kz >= 0.0) & (kz < 9.0), kz, splat<N>(0.0));  // NaN/inf input: index 0, result NaN
  const vd kd = trunc_index<N>(kz, k);
  const vd c = 0.125 * kd;
  const vd zp = (z - c) / (1.0 + z * c);
  const vd w = zp * zp, w2 = w * w;
  const vd poly =
      (1.0 - w * (1.0 / 3.0)) + w2 * ((1.0 / 5.0 - w * (1.0 / 7.0)) + w2 * (1.0 / 9.0 - w * (1.0 / 11.0)));
  vd a = atan_eighths<N>(k) + zp * poly;
  a = select<N>(swap, 0.5 * std::numbers::pi - a, a);
  a = select<N>(x < 0.0, std::numbers::pi - a, a);
  a = select<N>(y < 0.0, -a, a);
  return select<N>(zero, splat<N>(0.0), a);
}

}  // namespace
}  // namespace fdyn::simd_lanes
