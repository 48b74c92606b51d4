#pragma once
//! The strip loop of strip_kernel.hpp for N lanes; included by exactly one translation unit per
//! instruction set (internal linkage, see math/simd_lanes.hpp). The operations and their order are
//! those of surface_loads_scalar() (lifting_surface.cpp).
#include <cmath>
#include <cstring>
#include <numbers>

#include "fdyn/aero/strip_kernel.hpp"
#include "fdyn/math/simd_lanes.hpp"

namespace fdyn::aero_detail {
namespace {

template <int N>
inline typename simd_lanes::V<N>::d vmax(typename simd_lanes::V<N>::d a, typename simd_lanes::V<N>::d b) {
  return simd_lanes::select<N>(a < b, b, a);  // std::max(a, b)
}
template <int N>
inline typename simd_lanes::V<N>::d vclamp01(typename simd_lanes::V<N>::d v) {  // std::clamp(v, 0.0, 1.0)
  namespace sl = simd_lanes;
  return sl::select<N>(v < 0.0, sl::splat<N>(0.0), sl::select<N>(1.0 < v, sl::splat<N>(1.0), v));
}
//! wrap_pi of lifting_surface.cpp: |a| <= pi ? a : std::remainder(a, 2 pi), lane by lane.
template <int N>
inline typename simd_lanes::V<N>::d vwrap_pi(typename simd_lanes::V<N>::d a) {
  namespace sl = simd_lanes;
  constexpr double kPi = std::numbers::pi;
  const typename sl::V<N>::m inside = sl::abs<N>(a) <= kPi;
  if (sl::any<N>(~inside))
    for (int l = 0; l < N; ++l)
      if (!inside[l]) a[l] = std::remainder(a[l], 2.0 * kPi);
  return a;
}
//! RotorWash::weight() lane by lane (WashLanes of lifting_surface.cpp).
template <int N>
inline typename simd_lanes::V<N>::d wash_weights(const StripWash& w, typename simd_lanes::V<N>::d px,
                                                 typename simd_lanes::V<N>::d py, typename simd_lanes::V<N>::d pz) {
  namespace sl = simd_lanes;
  using vd = typename sl::V<N>::d;
  const vd ex = px - w.hx, ey = py - w.hy, ez = pz - w.hz;
  const vd s = w.skewed ? ((ex * w.nx + ey * w.ny) + ez * w.nz) * w.inv_c : (ex * w.dx + ey * w.dy) + ez * w.dz;
  const vd rx = ex - s * w.dx, ry = ey - s * w.dy, rz = ez - s * w.dz;
  const vd r = sl::sqrt<N>((rx * rx + ry * ry) + rz * rz);
  const vd u = vclamp01<N>((w.edge - r) * w.inv_band);
  return sl::select<N>(s <= 0.0, sl::splat<N>(0.0), u * u * (3.0 - 2.0 * u));
}

//! Each strip's flow and angle, from the first pass of the strip kernel over one surface.
template <int N>
struct StripFlow {
  static constexpr int kVectors = kStripArrayLength / N;
  typename simd_lanes::V<N>::d u[kVectors], wn[kVectors], V2[kVectors], alpha[kVectors], wash[kVectors];
};

//! The first pass over one surface: each strip's velocity, rotor wash, in-plane speed and angle.
template <int N>
inline void strip_flow(const StripKernelInput& in, StripFlow<N>& fl) {
  namespace sl = simd_lanes;
  using vd = typename sl::V<N>::d;
  using vm = typename sl::V<N>::m;
  const StripArrays& A = *in.arrays;
  for (int i = 0; i < in.strips; i += N) {
    const int v = i / N;
    // The strip's flow: velocity relative to the air, rotor wash, in-plane speed, geometric angle.
    const vd px = sl::load<N>(A.x + i), py = sl::load<N>(A.y + i), pz = sl::load<N>(A.z + i);
    const vd ax = px - in.cg[0], ay = py - in.cg[1], az = pz - in.cg[2];  // pos - cg
    vd vx = in.va[0] + (in.om[1] * az - in.om[2] * ay);                     // v_air + omega x (pos - cg)
    vd vy = in.va[1] + (in.om[2] * ax - in.om[0] * az);
    vd vz = in.va[2] + (in.om[0] * ay - in.om[1] * ax);
    vd wash_w = sl::splat<N>(0.0);
    for (int w = 0; w < in.wash_count; ++w) {
      const StripWash& wl = in.wash[w];
      if (wl.none) continue;
      const vd wt = wash_weights<N>(wl, px, py, pz);
      const vm inside = wt > 0.0;
      if (!sl::any<N>(inside)) continue;
      vx = sl::select<N>(inside, vx - wt * wl.vx, vx);
      vy = sl::select<N>(inside, vy - wt * wl.vy, vy);
      vz = sl::select<N>(inside, vz - wt * wl.vz, vz);
      wash_w = sl::select<N>(inside, vmax<N>(wash_w, wt), wash_w);
    }
    const vd u = (vx * in.xs[0] + vy * in.xs[1]) + vz * in.xs[2];
    const vd wn = (vx * in.ys[0] + vy * in.ys[1]) + vz * in.ys[2];
    vd alpha = sl::atan2_fast<N>(-wn, u) + in.alpha_shift;
    for (int c = 0; c < in.n_controls; ++c) {
      if (!(in.active_controls >> c & 1u)) continue;
      vm covered;
      std::memcpy(&covered, A.control_mask[c] + i, sizeof covered);
      alpha = sl::select<N>(covered, alpha + in.control_angle[c] * sl::load<N>(A.control_factor[c] + i), alpha);
    }
    fl.u[v] = u;
    fl.wn[v] = wn;
    fl.V2[v] = u * u + wn * wn;
    fl.alpha[v] = alpha;
    fl.wash[v] = wash_w;
  }
}

//! The second pass over one surface: the strip solutions, forces and moments, and the sums.
template <int N>
inline void strip_loads(const StripKernelInput& in, const StripFlow<N>& fl, StripSums& res) {
  namespace sl = simd_lanes;
  using vd = typename sl::V<N>::d;
  using vm = typename sl::V<N>::m;
  constexpr double kPi = std::numbers::pi;
  static_assert(kStripArrayLength % N == 0);
  static_assert(kStripPartials % N == 0);
  constexpr int G = kStripPartials / N;  // accumulator vectors per sum: strip i adds to partial i mod 4
  const StripArrays& A = *in.arrays;
  const vd zero = sl::splat<N>(0.0);
  vd a_f[G][3], a_m[G][3], a_fy[G], a_cl[G], a_wash[G], a_mae[G];
  for (int g = 0; g < G; ++g) {
    for (int c = 0; c < 3; ++c) a_f[g][c] = zero, a_m[g][c] = zero;
    a_fy[g] = zero, a_cl[g] = zero, a_wash[g] = zero, a_mae[g] = zero;
  }
  const double n_strips = in.strips;
  const double* T = in.table;
  for (int i = 0; i < in.strips; i += N) {
    const int v = i / N;
    const int g = v % G;
    const vd px = sl::load<N>(A.x + i), py = sl::load<N>(A.y + i), pz = sl::load<N>(A.z + i);
    const vd ax = px - in.cg[0], ay = py - in.cg[1], az = pz - in.cg[2];  // pos - cg
    const vd u = fl.u[v], wn = fl.wn[v], V2 = fl.V2[v], wash_w = fl.wash[v];
    vd alpha = fl.alpha[v];
    const vd V = sl::sqrt<N>(V2);
    // The strip solution (table), forces and moments.
    alpha = vwrap_pi<N>(alpha);
    const vd x = (alpha + kPi) * in.table_inv_step;
    // Node index, clamped to [0, table_last] in doubles (exact; NaN gives a negative index: 0), and
    // the first entry of its row.
    int j[N];
    vd kd = sl::trunc_index<N>(x, j);
    kd = sl::select<N>(kd < 0.0, sl::splat<N>(0.0), kd);
    kd = sl::select<N>(static_cast<double>(in.table_last) < kd, sl::splat<N>(static_cast<double>(in.table_last)), kd);
    sl::trunc_index<N>(4.0 * kd, j);
    const vd wgt = vclamp01<N>(x - kd);
    vd node[8];  // cl, cd_section, cm, alpha_i at node k, then at node k + 1
    sl::gather_rows4<N>(T, j, node);
    for (int l = 0; l < N; ++l) j[l] += 4;
    sl::gather_rows4<N>(T, j, node + 4);
    const vd cl = node[0] + wgt * (node[4] - node[0]);
    const vd cd_sec = node[1] + wgt * (node[5] - node[1]);
    const vd cm = node[2] + wgt * (node[6] - node[2]);
    const vd ai = node[3] + wgt * (node[7] - node[3]);
    const vd cd = vmax<N>(in.cxa0 + in.k_profile * cl * cl, cd_sec) + cl * cl * in.inv_piea;
    const vd mae = sl::abs<N>(vwrap_pi<N>(alpha - ai - in.alpha0));
    const vd qS = in.q_area * V2;
    const vd qV = in.q_area * V;  // qS / V
    const vd fx = qV * (cl * (-wn) - cd * u);
    const vd fy = qV * (cl * u - cd * wn);
    const vd F0 = fx * in.xs[0] + fy * in.ys[0], F1 = fx * in.xs[1] + fy * in.ys[1], F2 = fx * in.xs[2] + fy * in.ys[2];
    const vd cmq = qS * in.chord * cm;
    // Each lane adds to its partial sum (padding lanes and strips without in-plane flow add 0).
    const vm real = sl::iota<N>(static_cast<double>(i)) < n_strips;
    const vm loaded = real & ~(V2 < 1e-12);
    const vd M0 = (ay * F2 - az * F1) + cmq * in.zs[0];  // (pos - cg) x F + qS c cm z_s
    const vd M1 = (az * F0 - ax * F2) + cmq * in.zs[1];
    const vd M2 = (ax * F1 - ay * F0) + cmq * in.zs[2];
    a_f[g][0] = a_f[g][0] + sl::select<N>(loaded, F0, zero);
    a_f[g][1] = a_f[g][1] + sl::select<N>(loaded, F1, zero);
    a_f[g][2] = a_f[g][2] + sl::select<N>(loaded, F2, zero);
    a_m[g][0] = a_m[g][0] + sl::select<N>(loaded, M0, zero);
    a_m[g][1] = a_m[g][1] + sl::select<N>(loaded, M1, zero);
    a_m[g][2] = a_m[g][2] + sl::select<N>(loaded, M2, zero);
    a_fy[g] = a_fy[g] + sl::select<N>(loaded, fy, zero);
    a_cl[g] = a_cl[g] + sl::select<N>(loaded, cl, zero);
    a_mae[g] = sl::select<N>(loaded & (a_mae[g] < mae), mae, a_mae[g]);  // std::max
    a_wash[g] = a_wash[g] + sl::select<N>(real, wash_w / n_strips, zero);
  }
  // The four partial sums, combined as the scalar form does: (p0 + p1) + (p2 + p3).
  auto total = [](const vd (&a)[G]) {
    double p[kStripPartials];
    for (int g = 0; g < G; ++g)
      for (int l = 0; l < N; ++l) p[g * N + l] = a[g][l];
    return (p[0] + p[1]) + (p[2] + p[3]);
  };
  for (int c = 0; c < 3; ++c) {
    vd f[G], m[G];
    for (int g = 0; g < G; ++g) f[g] = a_f[g][c], m[g] = a_m[g][c];
    res.force[c] += total(f);
    res.moment[c] += total(m);
  }
  res.lift += total(a_fy);
  res.cl_sum += total(a_cl);
  res.wash_fraction += total(a_wash);
  for (int g = 0; g < G; ++g)
    for (int l = 0; l < N; ++l) res.max_alpha_eff = res.max_alpha_eff < a_mae[g][l] ? a_mae[g][l] : res.max_alpha_eff;
}

//! The strip kernel of `count` surfaces (at most kStripMaxSurfaces): first every surface's flow and
//! angles, then their solutions and sums, so that the strips' long sqrt/atan2 chains overlap across
//! strips and surfaces (the operations of each strip as in surface_loads_scalar()).
template <int N>
inline void strip_kernel_lanes(const StripKernelInput* in, int count, StripSums* res) {
  StripFlow<N> fl[kStripMaxSurfaces];
  for (int s = 0; s < count; ++s) strip_flow<N>(in[s], fl[s]);
  for (int s = 0; s < count; ++s) strip_loads<N>(in[s], fl[s], res[s]);
}

}  // namespace
}  // namespace fdyn::aero_detail
