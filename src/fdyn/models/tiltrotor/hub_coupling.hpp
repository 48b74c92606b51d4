#pragma once
//! The rotor/body acceleration coupling matrices of one rotor (TiltrotorVehicle::evaluate, eq. 3),
//! built from their 3x3 blocks. With the shaft/body rotation C_bs, C_sb = C_bs^T and
//! R = [r_hub]x (hub position from the CG, body axes):
//!   B = [[0, C_sb], [C_sb, -C_sb R]]   body accelerations y -> hub inputs of the rotor,
//!   T = [[C_bs, 0], [R C_bs, C_bs]]    shaft-axis hub loads -> body loads about the CG,
//! and with the rotor's acceleration response A: AB = A B, TAB = T A B.
//! Every element is the sum of the same products in the same order (sequential in the inner index)
//! as Eigen's dense 6x6 products of these matrices (lazy coefficient products, two rows per vector);
//! only the products with the zero blocks are left out, and adding those changes nothing but, at
//! most, the sign of a zero result. tests/unit/test_hub_coupling.cpp compares both forms bit for bit.
#include "fdyn/math/simd.hpp"
#include "fdyn/math/types.hpp"

namespace fdyn {

using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

struct HubCoupling {
  Mat3 C_bs, C_sb;  //!< shaft -> body, body -> shaft
  Mat3 RC;          //!< R C_bs
  Mat3 nCR;         //!< -C_sb R
  Mat6 AB, TAB;
};

//! Fills h from the rotation, the cross-product matrix of the hub position and A.
inline void hub_coupling(const Mat3& C_bs, const Mat3& R, const Mat6& A, HubCoupling& h) {
  h.C_bs = C_bs;
  h.C_sb = C_bs.transpose();
  h.RC = R * C_bs;
  h.nCR = -h.C_sb * R;
  // Two rows at a time (fdyn::simd: lane-wise IEEE operations, as Eigen's packets), column-major.
  using simd::vd;
  const double* a = A.data();
  double* ab = h.AB.data();
  // AB: columns 0..2 see only B's lower-left block C_sb (rows 3..5), columns 3..5 all of B.
  for (int j = 0; j < 3; ++j) {
    const vd c0 = simd::splat(h.C_sb(0, j)), c1 = simd::splat(h.C_sb(1, j)), c2 = simd::splat(h.C_sb(2, j));
    const vd n0 = simd::splat(h.nCR(0, j)), n1 = simd::splat(h.nCR(1, j)), n2 = simd::splat(h.nCR(2, j));
    for (int p = 0; p < 6; p += 2) {
      vd s = simd::load(a + 18 + p) * c0;
      s = s + simd::load(a + 24 + p) * c1;
      s = s + simd::load(a + 30 + p) * c2;
      simd::store(ab + 6 * j + p, s);
      vd t = simd::load(a + p) * c0;
      t = t + simd::load(a + 6 + p) * c1;
      t = t + simd::load(a + 12 + p) * c2;
      t = t + simd::load(a + 18 + p) * n0;
      t = t + simd::load(a + 24 + p) * n1;
      t = t + simd::load(a + 30 + p) * n2;
      simd::store(ab + 6 * (3 + j) + p, t);
    }
  }
  // TAB = T AB with T = [[C_bs, 0], [R C_bs, C_bs]]: rows 0, 1 see only T's first three columns.
  Mat6 T;
  T.block<3, 3>(0, 0) = C_bs;
  T.block<3, 3>(0, 3).setZero();
  T.block<3, 3>(3, 0) = h.RC;
  T.block<3, 3>(3, 3) = C_bs;
  const double* t = T.data();
  double* tab = h.TAB.data();
  for (int j = 0; j < 6; ++j) {
    const double* x = ab + 6 * j;
    const vd x0 = simd::splat(x[0]), x1 = simd::splat(x[1]), x2 = simd::splat(x[2]);
    const vd x3 = simd::splat(x[3]), x4 = simd::splat(x[4]), x5 = simd::splat(x[5]);
    vd s = simd::load(t) * x0;
    s = s + simd::load(t + 6) * x1;
    s = s + simd::load(t + 12) * x2;
    simd::store(tab + 6 * j, s);
    for (int p = 2; p < 6; p += 2) {
      vd r = simd::load(t + p) * x0;
      r = r + simd::load(t + 6 + p) * x1;
      r = r + simd::load(t + 12 + p) * x2;
      r = r + simd::load(t + 18 + p) * x3;
      r = r + simd::load(t + 24 + p) * x4;
      r = r + simd::load(t + 30 + p) * x5;
      simd::store(tab + 6 * j + p, r);
    }
  }
}

//! B y (the change of the rotor's hub inputs [omega_dot_s; specific_force_s]).
inline Vec6 hub_coupling_input(const HubCoupling& h, const Vec6& y) {
  Vec6 d;
  for (int i = 0; i < 3; ++i) {
    double s = h.C_sb(i, 0) * y(3);
    s += h.C_sb(i, 1) * y(4);
    s += h.C_sb(i, 2) * y(5);
    d(i) = s;
  }
  for (int i = 0; i < 3; ++i) {
    double s = h.C_sb(i, 0) * y(0);
    s += h.C_sb(i, 1) * y(1);
    s += h.C_sb(i, 2) * y(2);
    s += h.nCR(i, 0) * y(3);
    s += h.nCR(i, 1) * y(4);
    s += h.nCR(i, 2) * y(5);
    d(3 + i) = s;
  }
  return d;
}

}  // namespace fdyn
