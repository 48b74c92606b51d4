#pragma once
//! The element loop of blade_kernel.hpp for N lanes; included by exactly one translation unit per
//! instruction set (internal linkage, see math/simd_lanes.hpp). The operations and their order are
//! those of the scalar element loop in RotorModel::blade_loads (rotor_blade.cpp).
#include <numbers>

#include "fdyn/math/simd_lanes.hpp"
#include "fdyn/rotor/blade_kernel.hpp"

namespace fdyn::rotor_detail {
namespace {

//! cl, cd on the airfoil grid for N angles (SectionLookup::eval() lane by lane, all cells exact).
template <int N>
inline void grid_lookup(const double* grid, typename simd_lanes::V<N>::d alpha, typename simd_lanes::V<N>::d& cl,
                        typename simd_lanes::V<N>::d& cd) {
  namespace sl = simd_lanes;
  using vd = typename sl::V<N>::d;
  constexpr double kPi = std::numbers::pi;
  constexpr double kStep = 2.0 * kPi / kGridCells;
  vd a = alpha;
  if (sl::any<N>(~((a <= kWrapLimit) & (a >= -kWrapLimit))))
    for (int l = 0; l < N; ++l)
      if (!(a[l] <= kWrapLimit && a[l] >= -kWrapLimit)) {  // huge or non-finite: one remainder, no loop
        a[l] = __builtin_remainder(a[l], 2.0 * kPi);  // a libm call: no inline code from <cmath> here
        if (a[l] >= kPi) a[l] -= 2.0 * kPi;
      }
  while (sl::any<N>(a >= kPi)) a = sl::select<N>(a >= kPi, a - 2.0 * kPi, a);
  while (sl::any<N>(a < -kPi)) a = sl::select<N>(a < -kPi, a + 2.0 * kPi, a);
  const vd u = (a + kPi) * (1.0 / kStep);
  int i[N];
  vd id = sl::trunc_index<N>(u, i);
  // Clamp to [0, kGridCells - 1] (exact in doubles), then the node indices 2 i .. 2 i + 3.
  id = sl::select<N>(id < 0.0, sl::splat<N>(0.0), id);
  id = sl::select<N>(id >= static_cast<double>(kGridCells), sl::splat<N>(kGridCells - 1.0), id);
  const vd t = u - id;
  int j[N];
  sl::trunc_index<N>(id + id, j);
  vd node[4];  // cl, cd at node i, then at node i + 1
  sl::gather_rows4<N>(grid, j, node);
  const vd n0 = node[0], n1 = node[1], n2 = node[2], n3 = node[3];
  cl = n0 + t * (n2 - n0);
  cd = n1 + t * (n3 - n1);
}

template <int N, bool kRadialDrag>
inline void blade_kernel_lanes(const ElementArrays& A, int n_el, const double* grid, const BladeKernelInput& in,
                               BladeSums& r) {
  namespace sl = simd_lanes;
  using vd = typename sl::V<N>::d;
  using vm = typename sl::V<N>::m;
  static_assert(kPaddedElements % N == 0);
  double t_fn[kPaddedElements], t_ft[kPaddedElements], t_fb[kPaddedElements], t_mf[kPaddedElements],
      t_ml[kPaddedElements], t_mr[kPaddedElements], t_q[kPaddedElements];
  const vd zero = sl::splat<N>(0.0);
  const double T0 = in.T0, T1 = in.T1, P0 = in.P0, P1 = in.P1, R0 = in.R0, cb = in.cb, sb = in.sb, e = in.e;
  for (int k = 0; k < n_el; k += N) {
    const vd rho = sl::load<N>(A.rho + k), rbar = sl::load<N>(A.rbar + k), hcw = sl::load<N>(A.half_c_w + k);
    const vd vi = (in.l0 + in.grad * rbar) * in.kind;
    const vd UT = T0 + T1 * rho;
    const vd UP = P0 + P1 * rho + vi * cb;
    const vd U2 = UT * UT + UP * UP;
    const vm skip = U2 < 1e-12;  // U = 0: element skipped
    const vd U = sl::select<N>(skip, zero, sl::sqrt<N>(U2));
    const vd al = in.theta_b + sl::load<N>(A.twist + k) - sl::atan2_fast<N>(UP, UT);
    vd cl, cd;
    grid_lookup<N>(grid, al, cl, cd);
    const vd q = in.rho_air * hcw * U;  // times U: 0.5 rho c U^2 dr / U
    const vd fn = sl::select<N>(skip, zero, q * (cl * UT - cd * UP));
    const vd ft = sl::select<N>(skip, zero, -q * (cd * UT + cl * UP));
    sl::store<N>(t_fn + k, fn);
    sl::store<N>(t_ft + k, ft);
    if constexpr (kRadialDrag) sl::store<N>(t_fb + k, sl::select<N>(skip, zero, in.rho_air * hcw * cd * U * (R0 - vi * sb)));
    sl::store<N>(t_mf + k, rho * fn);
    sl::store<N>(t_ml + k, rho * ft);
    sl::store<N>(t_mr + k, sl::load<N>(A.r + k) * fn);
    sl::store<N>(t_q + k, (e + rho * cb) * ft);
  }
  for (int k = 0; k < n_el; ++k) {  // in element order: the sums of the scalar loop
    r.fn += t_fn[k];
    r.ft += t_ft[k];
    if constexpr (kRadialDrag) r.fb += t_fb[k];
    r.m_flap += t_mf[k];
    r.m_lag += t_ml[k];
    r.m_rt += t_mr[k];
    r.q_shaft -= t_q[k];
  }
}

//! Blades in lanes: lane l holds blade b0 + l (lanes past the last blade repeat it and are not
//! stored). The operations of blade_kernel_lanes on each lane, element by element in element order.
template <int N, bool kRadialDrag>
inline void blades_kernel_lanes(const ElementArrays& A, int n_el, const double* grid, const BladeKernelInput* in,
                                int n_blades, BladeSums* out) {
  namespace sl = simd_lanes;
  using vd = typename sl::V<N>::d;
  using vm = typename sl::V<N>::m;
  const vd zero = sl::splat<N>(0.0);
  const double e = in[0].e, l0 = in[0].l0, kind = in[0].kind, rho_air = in[0].rho_air;  // the rotor's
  for (int b0 = 0; b0 < n_blades; b0 += N) {
    vd T0, T1, P0, P1, R0, theta_b, cb, sb, grad;
    for (int l = 0; l < N; ++l) {
      const BladeKernelInput& bi = in[b0 + l < n_blades ? b0 + l : n_blades - 1];
      T0[l] = bi.T0;
      T1[l] = bi.T1;
      P0[l] = bi.P0;
      P1[l] = bi.P1;
      R0[l] = bi.R0;
      theta_b[l] = bi.theta_b;
      cb[l] = bi.cb;
      sb[l] = bi.sb;
      grad[l] = bi.grad;
    }
    vd s_fn = zero, s_ft = zero, s_fb = zero, s_mf = zero, s_ml = zero, s_mr = zero, s_q = zero;
    for (int k = 0; k < n_el; ++k) {
      const double rho = A.rho[k], rbar = A.rbar[k], hcw = A.half_c_w[k];
      const vd vi = (l0 + grad * rbar) * kind;
      const vd UT = T0 + T1 * rho;
      const vd UP = P0 + P1 * rho + vi * cb;
      const vd U2 = UT * UT + UP * UP;
      const vm skip = U2 < 1e-12;  // U = 0: element skipped
      const vd U = sl::select<N>(skip, zero, sl::sqrt<N>(U2));
      const vd al = theta_b + A.twist[k] - sl::atan2_fast<N>(UP, UT);
      vd cl, cd;
      grid_lookup<N>(grid, al, cl, cd);
      const double rho_hcw = rho_air * hcw;
      const vd q = rho_hcw * U;  // times U: 0.5 rho c U^2 dr / U
      const vd fn = sl::select<N>(skip, zero, q * (cl * UT - cd * UP));
      const vd ft = sl::select<N>(skip, zero, -q * (cd * UT + cl * UP));
      s_fn = s_fn + fn;
      s_ft = s_ft + ft;
      if constexpr (kRadialDrag) s_fb = s_fb + sl::select<N>(skip, zero, rho_hcw * cd * U * (R0 - vi * sb));
      s_mf = s_mf + rho * fn;
      s_ml = s_ml + rho * ft;
      s_mr = s_mr + A.r[k] * fn;
      s_q = s_q - (e + rho * cb) * ft;
    }
    for (int l = 0; l < N && b0 + l < n_blades; ++l) {
      BladeSums& r = out[b0 + l];
      r.ft = s_ft[l];
      r.fn = s_fn[l];
      r.fb = s_fb[l];
      r.m_flap = s_mf[l];
      r.m_lag = s_ml[l];
      r.m_rt = s_mr[l];
      r.q_shaft = s_q[l];
    }
  }
}

template <int N>
inline void blades_kernel_dispatch(const ElementArrays& A, int n_el, const double* grid, const BladeKernelInput* in,
                                   int n_blades, BladeSums* out) {
  if (in[0].radial_drag)
    blades_kernel_lanes<N, true>(A, n_el, grid, in, n_blades, out);
  else
    blades_kernel_lanes<N, false>(A, n_el, grid, in, n_blades, out);
}

template <int N>
inline void blade_kernel_dispatch(const ElementArrays& A, int n_el, const double* grid, const BladeKernelInput& in,
                                  BladeSums& r) {
  if (in.radial_drag)
    blade_kernel_lanes<N, true>(A, n_el, grid, in, r);
  else
    blade_kernel_lanes<N, false>(A, n_el, grid, in, r);
}

}  // namespace
}  // namespace fdyn::rotor_detail
