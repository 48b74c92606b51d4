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

//! The seven terms of the blade sums of N elements (fields of BladeSums; q_shaft's term is
//! subtracted).
template <int N>
struct ElementTerms {
  typename simd_lanes::V<N>::d fn, ft, fb, m_flap, m_lag, m_rt, q_shaft;
};

//! An element's flow, lane by lane: induced velocity, the velocities U_T, U_P and U (0 where the
//! element is skipped) and the angle of attack.
template <int N>
struct ElementFlow {
  typename simd_lanes::V<N>::d vi, UT, UP, U, al;
  typename simd_lanes::V<N>::m skip;
};

//! The first part of element_terms: the flow (the operations of the scalar element loop's first pass).
template <int N, class E, class B>
inline ElementFlow<N> element_flow(E rho, E rbar, E twist, B T0, B T1, B P0, B P1, B theta_b, B cb, B grad, double l0,
                                   double kind) {
  namespace sl = simd_lanes;
  using vd = typename sl::V<N>::d;
  ElementFlow<N> f;
  f.vi = (l0 + grad * rbar) * kind;
  f.UT = T0 + T1 * rho;
  f.UP = P0 + P1 * rho + f.vi * cb;
  const vd U2 = f.UT * f.UT + f.UP * f.UP;
  f.skip = U2 < 1e-12;  // U = 0: element skipped
  f.U = sl::select<N>(f.skip, sl::splat<N>(0.0), sl::sqrt<N>(U2));
  f.al = theta_b + twist - sl::atan2_fast<N>(f.UP, f.UT);
  return f;
}

//! The second part of element_terms: the section lookup and the element's terms of the sums.
template <int N, bool kRadialDrag, class E, class B>
inline ElementTerms<N> element_loads(const double* grid, const ElementFlow<N>& f, E rho, E hcw, E r, B R0, B cb, B sb,
                                     double e, double rho_air) {
  namespace sl = simd_lanes;
  using vd = typename sl::V<N>::d;
  const vd zero = sl::splat<N>(0.0);
  const vd vi = f.vi, UT = f.UT, UP = f.UP, U = f.U;
  const typename sl::V<N>::m skip = f.skip;
  vd cl, cd;
  grid_lookup<N>(grid, f.al, cl, cd);
  const vd q = rho_air * hcw * U;  // times U: 0.5 rho c U^2 dr / U
  ElementTerms<N> t;
  t.fn = sl::select<N>(skip, zero, q * (cl * UT - cd * UP));
  t.ft = sl::select<N>(skip, zero, -q * (cd * UT + cl * UP));
  t.fb = kRadialDrag ? sl::select<N>(skip, zero, rho_air * hcw * cd * U * (R0 - vi * sb)) : zero;
  t.m_flap = rho * t.fn;
  t.m_lag = rho * t.ft;
  t.m_rt = r * t.fn;
  t.q_shaft = (e + rho * cb) * t.ft;
  return t;
}

//! One element's terms, lane by lane, the operations of the scalar element loop. Either the element
//! or the blade differs between the lanes: E (the element's constants) and B (the blade's terms)
//! are each a vector or a double, and every lane gets the same IEEE operations either way.
template <int N, bool kRadialDrag, class E, class B>
inline ElementTerms<N> element_terms(const double* grid, E rho, E rbar, E hcw, E twist, E r, B T0, B T1, B P0, B P1,
                                     B R0, B theta_b, B cb, B sb, B grad, double e, double l0, double kind,
                                     double rho_air) {
  const ElementFlow<N> f = element_flow<N>(rho, rbar, twist, T0, T1, P0, P1, theta_b, cb, grad, l0, kind);
  return element_loads<N, kRadialDrag>(grid, f, rho, hcw, r, R0, cb, sb, e, rho_air);
}

template <int N, bool kRadialDrag>
inline void blade_kernel_lanes(const ElementArrays& A, int n_el, const double* grid, const BladeKernelInput& in,
                               BladeSums& r) {
  namespace sl = simd_lanes;
  static_assert(kPaddedElements % N == 0);
  double t_fn[kPaddedElements], t_ft[kPaddedElements], t_fb[kPaddedElements], t_mf[kPaddedElements],
      t_ml[kPaddedElements], t_mr[kPaddedElements], t_q[kPaddedElements];
  for (int k = 0; k < n_el; k += N) {
    const ElementTerms<N> t = element_terms<N, kRadialDrag>(
        grid, sl::load<N>(A.rho + k), sl::load<N>(A.rbar + k), sl::load<N>(A.half_c_w + k), sl::load<N>(A.twist + k),
        sl::load<N>(A.r + k), in.T0, in.T1, in.P0, in.P1, in.R0, in.theta_b, in.cb, in.sb, in.grad, in.e, in.l0,
        in.kind, in.rho_air);
    sl::store<N>(t_fn + k, t.fn);
    sl::store<N>(t_ft + k, t.ft);
    if constexpr (kRadialDrag) sl::store<N>(t_fb + k, t.fb);
    sl::store<N>(t_mf + k, t.m_flap);
    sl::store<N>(t_ml + k, t.m_lag);
    sl::store<N>(t_mr + k, t.m_rt);
    sl::store<N>(t_q + k, t.q_shaft);
  }
  // The sums of the scalar loop: each half of the elements in element order, then the two halves.
  BladeSums h[2] = {};
  const int n0 = element_half(n_el);
  for (int k = 0; k < n_el; ++k) {
    BladeSums& a = h[k < n0 ? 0 : 1];
    a.fn += t_fn[k];
    a.ft += t_ft[k];
    if constexpr (kRadialDrag) a.fb += t_fb[k];
    a.m_flap += t_mf[k];
    a.m_lag += t_ml[k];
    a.m_rt += t_mr[k];
    a.q_shaft -= t_q[k];
  }
  r.fn += h[0].fn + h[1].fn;
  r.ft += h[0].ft + h[1].ft;
  if constexpr (kRadialDrag) r.fb += h[0].fb + h[1].fb;
  r.m_flap += h[0].m_flap + h[1].m_flap;
  r.m_lag += h[0].m_lag + h[1].m_lag;
  r.m_rt += h[0].m_rt + h[1].m_rt;
  r.q_shaft += h[0].q_shaft + h[1].q_shaft;
}

//! One blade per lane: the kernel inputs of blade_kernel_lanes that differ between blades.
template <int N>
struct LaneBlades {
  typename simd_lanes::V<N>::d T0, T1, P0, P1, R0, theta_b, cb, sb, grad;
};

//! r += t lane by lane, the terms of one element added to the sums (q_shaft's subtracted; fb only
//! with radial drag).
template <bool kRadialDrag, int N>
inline void accumulate(ElementTerms<N>& r, const ElementTerms<N>& t) {
  r.fn = r.fn + t.fn;
  r.ft = r.ft + t.ft;
  if constexpr (kRadialDrag) r.fb = r.fb + t.fb;
  r.m_flap = r.m_flap + t.m_flap;
  r.m_lag = r.m_lag + t.m_lag;
  r.m_rt = r.m_rt + t.m_rt;
  r.q_shaft = r.q_shaft - t.q_shaft;
}

//! The elements k0..k1-1 of N blades, one per lane, element by element (the element constants
//! shared by the lanes), each lane summing in element order.
template <int N, bool kRadialDrag>
inline ElementTerms<N> lane_element_sums(const ElementArrays& A, int k0, int k1, const double* grid,
                                         const LaneBlades<N>& b, double e, double l0, double kind, double rho_air) {
  const typename simd_lanes::V<N>::d zero = simd_lanes::splat<N>(0.0);
  ElementTerms<N> r{zero, zero, zero, zero, zero, zero, zero};
  // Two passes: every element's flow and angle first (the elements' sqrt and atan2 chains overlap),
  // then the section lookups and the sums.
  ElementFlow<N> flow[kPaddedElements];
  for (int k = k0; k < k1; ++k)
    flow[k] = element_flow<N>(A.rho[k], A.rbar[k], A.twist[k], b.T0, b.T1, b.P0, b.P1, b.theta_b, b.cb, b.grad, l0,
                              kind);
  for (int k = k0; k < k1; ++k) {
    const ElementTerms<N> t =
        element_loads<N, kRadialDrag>(grid, flow[k], A.rho[k], A.half_c_w[k], A.r[k], b.R0, b.cb, b.sb, e, rho_air);
    accumulate<kRadialDrag>(r, t);
  }
  return r;
}

template <int N>
inline ElementTerms<N> add_terms(const ElementTerms<N>& a, const ElementTerms<N>& b) {
  return {a.fn + b.fn, a.ft + b.ft, a.fb + b.fb, a.m_flap + b.m_flap, a.m_lag + b.m_lag, a.m_rt + b.m_rt,
          a.q_shaft + b.q_shaft};
}

//! The blade sums of N blades, one per lane: per lane the operations of blade_kernel_lanes (each
//! half of the elements in element order, then half 0 + half 1).
template <int N, bool kRadialDrag>
inline ElementTerms<N> blade_element_sums(const ElementArrays& A, int n_el, const double* grid, const LaneBlades<N>& b,
                                          double e, double l0, double kind, double rho_air) {
  const int n0 = element_half(n_el);
  return add_terms<N>(lane_element_sums<N, kRadialDrag>(A, 0, n0, grid, b, e, l0, kind, rho_air),
                      lane_element_sums<N, kRadialDrag>(A, n0, n_el, grid, b, e, l0, kind, rho_air));
}

//! The same for N blades with 2N lanes: the lower N lanes take the first half of the elements, the
//! upper N lanes the same blades' second half (the padding element after an odd count adds zero
//! terms: zero chord), so each step evaluates an element of both halves; then the halves are added.
template <int N, bool kRadialDrag>
inline ElementTerms<N> blade_element_sums_paired(const ElementArrays& A, int n_el, const double* grid,
                                                 const LaneBlades<N>& b, double e, double l0, double kind,
                                                 double rho_air) {
  namespace sl = simd_lanes;
  constexpr int W = 2 * N;
  using vw = typename sl::V<W>::d;
  const int n0 = element_half(n_el);
  LaneBlades<W> w;
  w.T0 = sl::twice<W>(b.T0), w.T1 = sl::twice<W>(b.T1), w.P0 = sl::twice<W>(b.P0), w.P1 = sl::twice<W>(b.P1);
  w.R0 = sl::twice<W>(b.R0), w.theta_b = sl::twice<W>(b.theta_b), w.cb = sl::twice<W>(b.cb);
  w.sb = sl::twice<W>(b.sb), w.grad = sl::twice<W>(b.grad);
  const vw zero = sl::splat<W>(0.0);
  ElementTerms<W> r{zero, zero, zero, zero, zero, zero, zero};
  // Two passes (as the scalar element loop): every element's flow and angle first, so that the
  // elements' sqrt and atan2 chains overlap, then the section lookups and the sums.
  ElementFlow<W> flow[kPaddedElements / 2];
  for (int k = 0; k < n0; ++k) {
    const int k1 = n0 + k;  // <= n_el: at most the padding element
    flow[k] = element_flow<W>(sl::halves<W>(A.rho[k], A.rho[k1]), sl::halves<W>(A.rbar[k], A.rbar[k1]),
                              sl::halves<W>(A.twist[k], A.twist[k1]), w.T0, w.T1, w.P0, w.P1, w.theta_b, w.cb, w.grad,
                              l0, kind);
  }
  for (int k = 0; k < n0; ++k) {
    const int k1 = n0 + k;
    const ElementTerms<W> t = element_loads<W, kRadialDrag>(grid, flow[k], sl::halves<W>(A.rho[k], A.rho[k1]),
                                                            sl::halves<W>(A.half_c_w[k], A.half_c_w[k1]),
                                                            sl::halves<W>(A.r[k], A.r[k1]), w.R0, w.cb, w.sb, e,
                                                            rho_air);
    accumulate<kRadialDrag>(r, t);
  }
  auto join = [](vw v) { return sl::lower_half<W>(v) + sl::upper_half<W>(v); };
  return {join(r.fn), join(r.ft), join(r.fb), join(r.m_flap), join(r.m_lag), join(r.m_rt), join(r.q_shaft)};
}

//! The blade pass (blade_kernel.hpp BladePass), lanes of N blades. Each line repeats the scalar
//! expression of RotorModel::blade_input, evaluate (flap equation, hub-load terms) or accel_blade
//! with the rotor's terms precomputed as there.
template <int N, bool kRadialDrag, bool kAccel, bool kPaired = false>
inline void blade_pass_lanes(const ElementArrays& A, int n_el, const double* grid, const BladePassRotor& R,
                             const BladePassBlades& B, int n_blades, BladePassOut& out) {
  namespace sl = simd_lanes;
  using vd = typename sl::V<N>::d;
  static_assert(kPassBlades % N == 0);
  for (int b0 = 0; b0 < n_blades; b0 += N) {
    const vd cp = sl::load<N>(B.cp + b0), sp = sl::load<N>(B.sp + b0), cb = sl::load<N>(B.cb + b0),
             sb = sl::load<N>(B.sb + b0), beta = sl::load<N>(B.beta + b0), beta_dot = sl::load<N>(B.beta_dot + b0);
    // Kernel inputs (RotorModel::blade_input).
    const vd w_er = R.neg_wx * cp + R.s_wz * sp, w_et = R.wx * sp + R.s_wz * cp;
    const vd V_r = -(R.Vx * cp - R.s_Vz * sp);
    const vd V_et = R.Vx * sp + R.s_Vz * cp, V_n = R.Vy * cb - V_r * sb, V_b = V_r * cb + R.Vy * sb;
    LaneBlades<N> lb;
    lb.T0 = V_et + R.se_wy + R.W_e;
    lb.T1 = R.s * cb * R.wy - R.s * sb * w_er + R.W * cb;
    lb.P0 = V_n - R.s_e * cb * w_et;
    lb.P1 = R.neg_s * w_et + beta_dot;
    lb.R0 = -V_b + R.s_e * sb * w_et;
    lb.theta_b = R.collective + R.cyclic_cos * cp + R.cyclic_sin * sp - R.k_delta3 * beta;
    lb.cb = cb;
    lb.sb = sb;
    lb.grad = R.lc * cp + R.ls * sp;
    ElementTerms<N> br;
    if constexpr (kPaired)
      br = blade_element_sums_paired<N, kRadialDrag>(A, n_el, grid, lb, R.e, R.l0, R.kind, R.rho_air);
    else
      br = blade_element_sums<N, kRadialDrag>(A, n_el, grid, lb, R.e, R.l0, R.kind, R.rho_air);
    // Flap acceleration (evaluate's flap_accel).
    const vd G = R.neg_wd_sx * sp - R.wd_z * cp + (R.neg_w2_sx * cp + R.w2_z * sp);
    const vd f_n = (R.fx * cp - R.s_fz * sp) * sb + R.fy * cb;
    const vd bdd = (br.m_flap - R.flap_spring * (beta - R.precone) - R.s_beta * f_n - R.i_beta_a * G -
                    sb * (R.cf_s + R.cf_i * cb)) / R.i_beta;
    sl::store<N>(out.beta_ddot + b0, bdd);
    // The blade's hub-load terms (evaluate's add_blade, weight 1).
    const vd f_nn = br.fn - (R.s_beta * bdd + R.sa_axis * G);
    const vd a_r = -f_nn * sb + br.fb * cb + (R.cr_m + R.cr_s * cb);
    const vd a_y = f_nn * cb + br.fb * sb;
    const vd ks = R.flap_spring * (beta - R.precone);
    sl::store<N>(out.force[0] + b0, br.ft * sp - a_r * cp);
    sl::store<N>(out.force[1] + b0, a_y);
    sl::store<N>(out.force[2] + b0, R.s * (br.ft * cp + a_r * sp));
    sl::store<N>(out.moment[0] + b0, R.s * ((br.m_lag * sb * cp - ks * sp) - R.e * a_y * sp));
    sl::store<N>(out.moment[1] + b0, R.s * (R.e * br.ft + br.m_lag * cb));
    sl::store<N>(out.moment[2] + b0, R.neg_e * a_y * cp - br.m_lag * sb * sp - ks * cp);
    sl::store<N>(out.thrust_aero + b0, br.fn * cb + br.fb * sb);
    sl::store<N>(out.m_c + b0, br.m_rt * cp);
    sl::store<N>(out.m_s + b0, br.m_rt * sp);
    sl::store<N>(out.torque + b0, br.q_shaft);
    if constexpr (kAccel) {  // accel_blade
      const vd zero = sl::splat<N>(0.0);
      const vd q0 = R.neg_s * sp, q2 = -cp;
      const vd n0 = sb * cp, n1 = cb, n2 = R.neg_s * sb * sp;
      sl::store<N>(out.flap[0] + b0, R.neg_ka * q0);
      sl::store<N>(out.flap[1] + b0, zero);
      sl::store<N>(out.flap[2] + b0, R.neg_ka * q2);
      sl::store<N>(out.flap[3] + b0, R.neg_ks * n0);
      sl::store<N>(out.flap[4] + b0, R.neg_ks * n1);
      sl::store<N>(out.flap[5] + b0, R.neg_ks * n2);
      sl::store<N>(out.g[0] + b0, R.c1 * q0);
      sl::store<N>(out.g[1] + b0, zero);
      sl::store<N>(out.g[2] + b0, R.c1 * q2);
      sl::store<N>(out.g[3] + b0, R.neg_c2 * n0);
      sl::store<N>(out.g[4] + b0, R.neg_c2 * n1);
      sl::store<N>(out.g[5] + b0, R.neg_c2 * n2);
      const vd ecb = R.e * cb;
      sl::store<N>(out.u[0] + b0, -n0);
      sl::store<N>(out.u[1] + b0, -n1);
      sl::store<N>(out.u[2] + b0, -n2);
      sl::store<N>(out.u[3] + b0, -ecb * q0);
      sl::store<N>(out.u[4] + b0, zero);
      sl::store<N>(out.u[5] + b0, -ecb * q2);
    }
  }
}

//! kPaired: the elements in 2N lanes (blade_element_sums_paired), the rest in N.
template <int N, bool kPaired = false>
inline void blade_pass_dispatch(const ElementArrays& A, int n_el, const double* grid, const BladePassRotor& R,
                                const BladePassBlades& B, int n_blades, BladePassOut& out) {
  if (R.radial_drag) {
    if (R.accel) blade_pass_lanes<N, true, true, kPaired>(A, n_el, grid, R, B, n_blades, out);
    else blade_pass_lanes<N, true, false, kPaired>(A, n_el, grid, R, B, n_blades, out);
  } else {
    if (R.accel) blade_pass_lanes<N, false, true, kPaired>(A, n_el, grid, R, B, n_blades, out);
    else blade_pass_lanes<N, false, false, kPaired>(A, n_el, grid, R, B, n_blades, out);
  }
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
