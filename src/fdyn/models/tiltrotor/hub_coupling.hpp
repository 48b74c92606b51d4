#pragma once
//! The rotor/body acceleration coupling of one rotor (TiltrotorVehicle::evaluate, eq. 3), from the
//! 3x3 blocks of its two maps. With the shaft/body rotation C_bs, C_sb = C_bs^T and R = [r_hub]x
//! (hub position from the CG, body axes):
//!   B = [[0, C_sb], [C_sb, -C_sb R]]   body accelerations y -> hub inputs of the rotor,
//!   T = [[C_bs, 0], [R C_bs, C_bs]]    shaft-axis hub loads -> body loads about the CG.
//! The rotor's load response is a sum of outer products A = sum_k u_k g_k^T (one per blade,
//! RotorAccelerationResponse), so the body-axis coupling T A B is the sum of (T u_k) (B^T g_k)^T and
//! the load change A B y is sum_k u_k (g_k . B y): six-vector products instead of 6x6 ones.
//! tests/unit/test_hub_coupling.cpp compares every map with the dense block matrices.
#include "fdyn/math/types.hpp"
#include "fdyn/rotor/rotor.hpp"

namespace fdyn {

using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

struct HubCoupling {
  Mat3 C_bs, C_sb;  //!< shaft -> body, body -> shaft
  Mat3 RC;          //!< R C_bs
  Mat3 nCR;         //!< -C_sb R
};

//! The blocks of B and T from the rotation and the cross-product matrix of the hub position.
inline HubCoupling hub_coupling(const Mat3& C_bs, const Mat3& R) {
  HubCoupling h;
  h.C_bs = C_bs;
  h.C_sb = C_bs.transpose();
  h.RC = R * C_bs;
  h.nCR = -h.C_sb * R;
  return h;
}

//! B y (the change of the rotor's hub inputs [omega_dot_s; specific_force_s]).
inline Vec6 hub_coupling_input(const HubCoupling& h, const Vec6& y) {
  Vec6 d;
  d.head<3>() = h.C_sb * y.tail<3>();
  d.tail<3>() = h.C_sb * y.head<3>() + h.nCR * y.tail<3>();
  return d;
}

//! B^T g (an input-space row of the rotor's response, seen from the body accelerations).
inline Vec6 hub_coupling_input_transpose(const HubCoupling& h, const Vec6& g) {
  Vec6 d;
  d.head<3>() = h.C_bs * g.tail<3>();
  d.tail<3>() = h.C_bs * g.head<3>() + h.nCR.transpose() * g.tail<3>();
  return d;
}

//! T l (shaft-axis hub loads [force_s; moment_s] -> body loads about the CG).
inline Vec6 hub_coupling_output(const HubCoupling& h, const Vec6& l) {
  Vec6 d;
  d.head<3>() = h.C_bs * l.head<3>();
  d.tail<3>() = h.RC * l.head<3>() + h.C_bs * l.tail<3>();
  return d;
}

//! K += T A B for the rotor's response A = sum_k u_k g_k^T.
inline void hub_coupling_add(const HubCoupling& h, const RotorAccelerationResponse& r, Mat6& K) {
  for (int k = 0; k < r.rank; ++k)
    K.noalias() += hub_coupling_output(h, r.u.col(k)) * hub_coupling_input_transpose(h, r.g.col(k)).transpose();
}

//! A B y: the change of the rotor's shaft-axis hub loads for the body accelerations y, given
//! da = B y (hub_coupling_input).
inline Vec6 hub_coupling_load_change(const RotorAccelerationResponse& r, const Vec6& da) {
  Vec6 dl = Vec6::Zero();
  for (int k = 0; k < r.rank; ++k) dl += r.u.col(k) * r.g.col(k).dot(da);
  return dl;
}

}  // namespace fdyn
