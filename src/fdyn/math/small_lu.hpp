#pragma once
//! Solution of a small dense linear system A x = b (fixed size N <= 8) by LU decomposition with
//! partial pivoting, written out for the compiler to unroll. It follows Eigen 3.4's
//! PartialPivLU<Matrix<double, N, N>>::solve() (pivot search, row swaps, column scaling, rank-1
//! updates, unit-lower then upper triangular solves with Eigen's pairwise sums) at a fraction of the
//! instructions (no dynamic-size kernels, no norm estimate), with one difference: the column scaling
//! and the upper solve multiply by the pivot's reciprocal instead of dividing by it (2 N - 1
//! divisions instead of N (N - 1) / 2 + N). Each such product differs from the quotient by at most
//! one rounding, so the solution agrees with Eigen's to round-off times the condition number (unit
//! test). A zero pivot gives inf/NaN, as Eigen. Pure function, no allocation.
//!
//! Most systems met in the models never exchange rows (the rotor/body coupling matrix is dominated
//! by its mass and inertia diagonal). lu_solve therefore first eliminates without exchanges, with
//! every index known at compile time so the matrix stays in registers, while checking that partial
//! pivoting would have kept each diagonal pivot (no entry below it larger in magnitude, the pivot
//! non-zero). Then the operations are exactly those of the pivoting form, and so are the bits; if
//! the check fails, the pivoting form solves the system from the start.
#include <cmath>
#include <utility>

#include "fdyn/math/simd.hpp"
#include "fdyn/math/types.hpp"

namespace fdyn {

namespace small_lu_detail {
//! Sum of t[lo..lo+len) in Eigen's order for an unvectorised fixed-size reduction: split in halves
//! (first half len/2), recursively.
inline double pairwise_sum(const double* t, int len) {
  if (len == 1) return t[0];
  const int h = len / 2;
  return pairwise_sum(t, h) + pairwise_sum(t + h, len - h);
}

//! The triangular solves L U x = b in place (L unit lower below the diagonal of a, U on and above
//! it); x holds b on entry (permuted, if rows were exchanged).
template <int N>
inline void lu_substitute(const double (&a)[N][N], double (&x)[N]) {
  double t[N];
#pragma GCC unroll 8
  for (int i = 1; i < N; ++i) {  // unit lower: x_i -= sum_{j<i} L_ij x_j
#pragma GCC unroll 8
    for (int j = 0; j < i; ++j) t[j] = a[i][j] * x[j];
    x[i] -= pairwise_sum(t, i);
  }
#pragma GCC unroll 8
  for (int i = N - 1; i >= 0; --i) {  // upper: x_i = (x_i - sum_{j>i} U_ij x_j) / U_ii
    const int len = N - 1 - i;
    if (len > 0) {
#pragma GCC unroll 8
      for (int j = 0; j < len; ++j) t[j] = a[i][i + 1 + j] * x[i + 1 + j];
      x[i] -= pairwise_sum(t, len);
    }
    x[i] *= 1.0 / a[i][i];
  }
}

//! Elimination without row exchanges, in place (the same operations as lu_solve_pivoting's when it
//! keeps every diagonal pivot). Returns false when partial pivoting would exchange rows, or a pivot
//! is zero or NaN: then a holds no usable factorisation.
template <int N>
inline bool lu_without_exchanges(double (&a)[N][N]) {
  bool kept = true;
#pragma GCC unroll 8
  for (int k = 0; k < N - 1; ++k) {
    const double d = std::abs(a[k][k]);
    kept &= d > 0.0;
#pragma GCC unroll 8
    for (int r = k + 1; r < N; ++r) kept &= !(std::abs(a[r][k]) > d);
    const double inv_piv = 1.0 / a[k][k];
#pragma GCC unroll 8
    for (int r = k + 1; r < N; ++r) a[r][k] *= inv_piv;
#pragma GCC unroll 8
    for (int r = k + 1; r < N; ++r)
#pragma GCC unroll 8
      for (int c = k + 1; c < N; ++c) a[r][c] -= a[k][c] * a[r][k];
  }
  return kept;
}

//! The general form: partial pivoting (row exchanges), the matrix in memory.
template <int N>
Eigen::Matrix<double, N, 1> lu_solve_pivoting(const Eigen::Matrix<double, N, N>& A,
                                              const Eigen::Matrix<double, N, 1>& b) {
  static_assert(N >= 2 && N <= 8, "lu_solve: 2 <= N <= 8");
  double a[N][N];  // a[row][col]
  for (int r = 0; r < N; ++r)
    for (int c = 0; c < N; ++c) a[r][c] = A(r, c);
  int perm[N];
  for (int i = 0; i < N; ++i) perm[i] = i;
#pragma GCC unroll 8
  for (int k = 0; k < N - 1; ++k) {
    int p = k;
    double big = std::abs(a[k][k]);
    for (int r = k + 1; r < N; ++r)
      if (std::abs(a[r][k]) > big) big = std::abs(a[r][k]), p = r;
    if (big != 0.0) {
      if (p != k) {
        for (int c = 0; c < N; ++c) std::swap(a[k][c], a[p][c]);
        std::swap(perm[k], perm[p]);
      }
      const double inv_piv = 1.0 / a[k][k];
      for (int r = k + 1; r < N; ++r) a[r][k] *= inv_piv;
    }
    // Rank-1 update, two columns per vector (each element gets the same one operation in any order).
#pragma GCC unroll 8
    for (int r = k + 1; r < N; ++r) {
      const simd::vd l = simd::splat(a[r][k]);
      int c = k + 1;
#pragma GCC unroll 4
      for (; c + 1 < N; c += 2) simd::store(&a[r][c], simd::load(&a[r][c]) - simd::load(&a[k][c]) * l);
      if (c < N) a[r][c] -= a[k][c] * a[r][k];
    }
  }
  double x[N];
  for (int i = 0; i < N; ++i) x[i] = b(perm[i]);
  lu_substitute<N>(a, x);
  Eigen::Matrix<double, N, 1> out;
  for (int i = 0; i < N; ++i) out(i) = x[i];
  return out;
}
}  // namespace small_lu_detail

//! x = A^-1 b (see the file comment): the elimination without row exchanges when partial pivoting
//! keeps the diagonal pivots, the pivoting form otherwise; the same bits either way.
template <int N>
Eigen::Matrix<double, N, 1> lu_solve(const Eigen::Matrix<double, N, N>& A, const Eigen::Matrix<double, N, 1>& b) {
  static_assert(N >= 2 && N <= 8, "lu_solve: 2 <= N <= 8");
  double a[N][N];
#pragma GCC unroll 8
  for (int r = 0; r < N; ++r)
#pragma GCC unroll 8
    for (int c = 0; c < N; ++c) a[r][c] = A(r, c);
  if (!small_lu_detail::lu_without_exchanges<N>(a)) return small_lu_detail::lu_solve_pivoting<N>(A, b);
  double x[N];
#pragma GCC unroll 8
  for (int i = 0; i < N; ++i) x[i] = b(i);
  small_lu_detail::lu_substitute<N>(a, x);
  Eigen::Matrix<double, N, 1> out;
#pragma GCC unroll 8
  for (int i = 0; i < N; ++i) out(i) = x[i];
  return out;
}

}  // namespace fdyn
