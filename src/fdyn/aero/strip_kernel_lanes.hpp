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

template <int N>
inline void strip_kernel_lanes(const StripKernelInput& in, StripSums& res) {
  namespace sl = simd_lanes;
  using vd = typename sl::V<N>::d;
  using vm = typename sl::V<N>::m;
  constexpr double kPi = std::numbers::pi;
  static_assert(kStripArrayLength % N == 0);
  const StripArrays& A = *in.arrays;
  double s_skip[kStripArrayLength], s_wash[kStripArrayLength], s_f[3][kStripArrayLength], s_m[3][kStripArrayLength],
      s_fy[kStripArrayLength], s_cl[kStripArrayLength], s_mae[kStripArrayLength];
  const double* T = in.table;
  for (int i = 0; i < in.strips; i += N) {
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
    const vd V2 = u * u + wn * wn;
    vd alpha = sl::atan2_fast<N>(-wn, u) + in.alpha_shift;
    for (int c = 0; c < in.n_controls; ++c) {
      if (!(in.active_controls >> c & 1u)) continue;
      vm covered;
      std::memcpy(&covered, A.control_mask[c] + i, sizeof covered);
      alpha = sl::select<N>(covered, alpha + in.control_angle[c] * sl::load<N>(A.control_factor[c] + i), alpha);
    }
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
    sl::store<N>(s_f[0] + i, F0);
    sl::store<N>(s_f[1] + i, F1);
    sl::store<N>(s_f[2] + i, F2);
    sl::store<N>(s_m[0] + i, (ay * F2 - az * F1) + cmq * in.zs[0]);  // (pos - cg) x F + qS c cm z_s
    sl::store<N>(s_m[1] + i, (az * F0 - ax * F2) + cmq * in.zs[1]);
    sl::store<N>(s_m[2] + i, (ax * F1 - ay * F0) + cmq * in.zs[2]);
    sl::store<N>(s_fy + i, fy);
    sl::store<N>(s_cl + i, cl);
    sl::store<N>(s_mae + i, mae);
    sl::store<N>(s_wash + i, wash_w);
    sl::store<N>(s_skip + i, sl::select<N>(V2 < 1e-12, sl::splat<N>(1.0), sl::splat<N>(0.0)));
  }
  // Sums in strip order (the additions of the scalar form).
  const double n_strips = in.strips;
  for (int i = 0; i < in.strips; ++i) {
    res.wash_fraction += s_wash[i] / n_strips;
    if (s_skip[i] != 0.0) continue;
    for (int c = 0; c < 3; ++c) res.force[c] += s_f[c][i];
    for (int c = 0; c < 3; ++c) res.moment[c] += s_m[c][i];
    res.max_alpha_eff = res.max_alpha_eff < s_mae[i] ? s_mae[i] : res.max_alpha_eff;  // std::max
    res.lift += s_fy[i];
    res.cl_sum += s_cl[i];
  }
}

}  // namespace
}  // namespace fdyn::aero_detail
