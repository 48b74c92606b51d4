#pragma once
//! The rotor/body acceleration coupling of one rotor (TiltrotorVehicle::evaluate, eq. 3), from the
//! blocks of its two maps. With the shaft/body rotation C_bs, C_sb = C_bs^T and R = [r_hub]x
//! (hub position from the CG, body axes):
//!   B = [[0, C_sb], [C_sb, -C_sb R]]   body accelerations y -> hub inputs of the rotor,
//!   T = [[C_bs, 0], [R C_bs, C_bs]]    shaft-axis hub loads -> body loads about the CG.
//! The rotor's load response is a sum of outer products A = sum_k u_k g_k^T (one per blade,
//! RotorAccelerationResponse), so the body-axis coupling T A B is the sum of (T u_k) (B^T g_k)^T and
//! the load change A B y is sum_k u_k (g_k . B y): six-vector products instead of 6x6 ones.
//! tests/unit/test_hub_coupling.cpp compares every map with the dense block matrices.
#include "fdyn/math/simd.hpp"
#include "fdyn/math/types.hpp"
#include "fdyn/rotor/rotor.hpp"

namespace fdyn {

using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

struct HubCoupling {
  Mat3 C_bs;    //!< shaft -> body
  Vec3 r_hub;   //!< [m] hub position from the CG, body axes (R = [r_hub]x)
};

//! The maps of one rotor from its rotation and hub position: R v = r_hub x v, so -C_sb R w =
//! C_sb (w x r_hub) and R C_bs v = r_hub x (C_bs v); no 3x3 products are formed.
inline HubCoupling hub_coupling(const Mat3& C_bs, const Vec3& r_hub) { return HubCoupling{C_bs, r_hub}; }

namespace hub_coupling_detail {
inline Vec3 mul(const Mat3& C, double x, double y, double z) {  // C (x, y, z)
  return Vec3(C(0, 0) * x + C(0, 1) * y + C(0, 2) * z, C(1, 0) * x + C(1, 1) * y + C(1, 2) * z,
              C(2, 0) * x + C(2, 1) * y + C(2, 2) * z);
}
inline Vec3 mul_t(const Mat3& C, double x, double y, double z) {  // C^T (x, y, z)
  return Vec3(C(0, 0) * x + C(1, 0) * y + C(2, 0) * z, C(0, 1) * x + C(1, 1) * y + C(2, 1) * z,
              C(0, 2) * x + C(1, 2) * y + C(2, 2) * z);
}
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return Vec3(a.y() * b.z() - a.z() * b.y(), a.z() * b.x() - a.x() * b.z(), a.x() * b.y() - a.y() * b.x());
}
}  // namespace hub_coupling_detail

//! B y (the change of the rotor's hub inputs [omega_dot_s; specific_force_s]):
//! [C_sb omega_dot; C_sb (f + omega_dot x r_hub)].
inline Vec6 hub_coupling_input(const HubCoupling& h, const Vec6& y) {
  namespace d = hub_coupling_detail;
  const Vec3 wd(y(3), y(4), y(5));
  const Vec3 f = Vec3(y(0), y(1), y(2)) + d::cross(wd, h.r_hub);
  const Vec3 a = d::mul_t(h.C_bs, wd.x(), wd.y(), wd.z()), b = d::mul_t(h.C_bs, f.x(), f.y(), f.z());
  Vec6 out;
  out << a, b;
  return out;
}

//! T l (shaft-axis hub loads [force_s; moment_s] -> body loads about the CG):
//! [C_bs l_f; r_hub x (C_bs l_f) + C_bs l_m].
inline Vec6 hub_coupling_output(const HubCoupling& h, const Vec6& l) {
  namespace d = hub_coupling_detail;
  const Vec3 f = d::mul(h.C_bs, l(0), l(1), l(2));
  const Vec3 m = d::cross(h.r_hub, f) + d::mul(h.C_bs, l(3), l(4), l(5));
  Vec6 out;
  out << f, m;
  return out;
}

//! B^T g (an input-space row of the rotor's response, seen from the body accelerations): with
//! g = [g_w; g_f], [C_bs g_f; C_bs g_w + r_hub x (C_bs g_f)], i.e. T applied to [g_f; g_w].
inline Vec6 hub_coupling_input_transpose(const HubCoupling& h, const Vec6& g) {
  Vec6 swapped;
  swapped << g.tail<3>(), g.head<3>();
  return hub_coupling_output(h, swapped);
}

//! K += T A B for the rotor's response A = sum_k u_k g_k^T.
inline void hub_coupling_add(const HubCoupling& h, const RotorAccelerationResponse& r, Mat6& K) {
  for (int k = 0; k < r.rank; ++k) {
    const Vec6 a = hub_coupling_output(h, r.u.col(k)), b = hub_coupling_input_transpose(h, r.g.col(k));
    for (int c = 0; c < 6; ++c) K.col(c) += b(c) * a;
  }
}

//! A B y: the change of the rotor's shaft-axis hub loads for the body accelerations y, given
//! da = B y (hub_coupling_input). The operations and their order are Eigen's for
//! dl = sum_k u_k (g_k . da) (the dot products pairwise in two lanes, lanes summed last), written
//! out in two-lane vectors built from da's elements (its elements are written one at a time; a
//! vector load of them would wait for the stores).
inline Vec6 hub_coupling_load_change(const RotorAccelerationResponse& r, const Vec6& da) {
  using simd::vd;
  const vd d01{da(0), da(1)}, d23{da(2), da(3)}, d45{da(4), da(5)};
  vd l01 = simd::splat(0.0), l23 = l01, l45 = l01;
  for (int k = 0; k < r.rank; ++k) {
    const double* g = &r.g(0, k);
    const double* u = &r.u(0, k);
    const vd p = simd::load(g) * d01 + (simd::load(g + 2) * d23 + simd::load(g + 4) * d45);
    const vd s = simd::splat(p[0] + p[1]);
    l01 = l01 + simd::load(u) * s;
    l23 = l23 + simd::load(u + 2) * s;
    l45 = l45 + simd::load(u + 4) * s;
  }
  Vec6 dl;
  simd::store(&dl(0), l01);
  simd::store(&dl(2), l23);
  simd::store(&dl(4), l45);
  return dl;
}

}  // namespace fdyn
