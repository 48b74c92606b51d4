#pragma once
//! The rotor/body acceleration coupling matrices of one rotor (TiltrotorVehicle::evaluate, eq. 3),
//! built from their 3x3 blocks. With the shaft/body rotation C_bs, C_sb = C_bs^T and
//! R = [r_hub]x (hub position from the CG, body axes):
//!   B = [[0, C_sb], [C_sb, -C_sb R]]   body accelerations y -> hub inputs of the rotor,
//!   T = [[C_bs, 0], [R C_bs, C_bs]]    shaft-axis hub loads -> body loads about the CG,
//! and with the rotor's acceleration response A: AB = A B, TAB = T A B.
//! Every element is the sum of the same products in the same order (sequential in the inner index)
//! as Eigen's dense 6x6 products of these matrices (lazy coefficient products); only the products
//! with the zero blocks are left out, and adding those changes nothing but, at most, the sign of a
//! zero result. tests/unit/test_hub_coupling.cpp compares both forms bit for bit.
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
  // AB: columns 0..2 see only B's lower-left block C_sb (rows 3..5), columns 3..5 all of B.
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 6; ++i) {
      double s = A(i, 3) * h.C_sb(0, j);
      s += A(i, 4) * h.C_sb(1, j);
      s += A(i, 5) * h.C_sb(2, j);
      h.AB(i, j) = s;
    }
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 6; ++i) {
      double s = A(i, 0) * h.C_sb(0, j);
      s += A(i, 1) * h.C_sb(1, j);
      s += A(i, 2) * h.C_sb(2, j);
      s += A(i, 3) * h.nCR(0, j);
      s += A(i, 4) * h.nCR(1, j);
      s += A(i, 5) * h.nCR(2, j);
      h.AB(i, 3 + j) = s;
    }
  // TAB: rows 0..2 see only T's upper-left block C_bs, rows 3..5 all of T.
  for (int j = 0; j < 6; ++j) {
    for (int i = 0; i < 3; ++i) {
      double s = C_bs(i, 0) * h.AB(0, j);
      s += C_bs(i, 1) * h.AB(1, j);
      s += C_bs(i, 2) * h.AB(2, j);
      h.TAB(i, j) = s;
    }
    for (int i = 0; i < 3; ++i) {
      double s = h.RC(i, 0) * h.AB(0, j);
      s += h.RC(i, 1) * h.AB(1, j);
      s += h.RC(i, 2) * h.AB(2, j);
      s += C_bs(i, 0) * h.AB(3, j);
      s += C_bs(i, 1) * h.AB(4, j);
      s += C_bs(i, 2) * h.AB(5, j);
      h.TAB(3 + i, j) = s;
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
