//! Linear response of the rotor to the hub's acceleration (declared in rotor.hpp): the part of the
//! flap equation (eq. 3) and of the hub loads driven by the shaft's angular acceleration and the
//! hub's specific force. RotorModel::evaluate() is affine in these two inputs (the aerodynamic
//! loads depend on the flap state and the velocities only), so this matrix lets a vehicle solve the
//! algebraic coupling "rotor loads <-> body acceleration" exactly with one rotor evaluation.
#include "fdyn/rotor/rotor.hpp"

#include <cmath>

#include "fdyn/math/fast_trig.hpp"
#include "fdyn/math/simd_lanes.hpp"

namespace fdyn {

// Columns: [omega_dot_s (3), specific_force_s (3)]. Per blade station, with the same kinematics as
// evaluate(): G = -s wdot_x sin psi - wdot_z cos psi (+ terms in omega, not acceleration),
// f_n = f . n, beta_ddot = (... - S_beta f_n - I_beta_a G) / I_beta, hub shear -(S_beta beta_ddot
// + int m r dr G) n, hinge moment e e_r x shear. The revolution average's stations: written out
// component by component, the six columns two per SIMD vector (math/simd_lanes.hpp) and the load
// rows summed row by row (AccelLoadSums). An individual blade: its rank-one term (accel_blade).
RotorModel::AccelStation RotorModel::accel_station(double cp, double sp, double cb, double sb) const {
  namespace sl = simd_lanes;
  using vd = sl::V<2>::d;
  const double s = p_.sense;
  const BladeInertia& I = inertia_;
  AccelStation st;
  st.er[0] = -cp;
  st.er[1] = 0.0;
  st.er[2] = s * sp;
  for (int j = 0; j < 3; ++j) st.n[j] = -sb * st.er[j] + cb * (j == 1 ? 1.0 : 0.0);  // -sb e_r + cb e_y
  const double dG[kAccelColumns] = {-s * sp, 0.0, -cp, 0.0, 0.0, 0.0};
  const double dfn[kAccelColumns] = {0.0, 0.0, 0.0, st.n[0], st.n[1], st.n[2]};
  for (int c = 0; c < 6; c += 2) {
    const vd g = sl::load<2>(dG + c);
    sl::store<2>(st.dG + c, g);
    sl::store<2>(st.dQ + c, -(I.s_beta * sl::load<2>(dfn + c) + I.i_beta_a * g) / I.i_beta);
  }
  return st;
}

void RotorModel::accel_add_load(const AccelStation& st, const double* dbdd, double wgt, AccelLoadSums& sums) const {
  namespace sl = simd_lanes;
  using vd = sl::V<2>::d;
  const BladeInertia& I = inertia_;
  const double e = p_.hinge_offset;
  const double sa_axis = I.s_beta + e * I.mass;  // int m r dr (as in evaluate)
  const double we = wgt * e;
  const double n0 = -st.n[0], n1 = -st.n[1], n2 = -st.n[2];
  for (int c = 0; c < 6; c += 2) {
    const vd g = I.s_beta * sl::load<2>(dbdd + c) + sa_axis * sl::load<2>(st.dG + c);
    const vd d0 = n0 * g, d1 = n1 * g, d2 = n2 * g;  // shear columns c, c + 1
    const vd m0 = we * (st.er[1] * d2 - st.er[2] * d1);  // e e_r x shear
    const vd m1 = we * (st.er[2] * d0 - st.er[0] * d2);
    const vd m2 = we * (st.er[0] * d1 - st.er[1] * d0);
    auto add = [&](int j, vd v) { sl::store<2>(sums.row[j] + c, sl::load<2>(sums.row[j] + c) + v); };
    add(0, wgt * d0);
    add(1, wgt * d1);
    add(2, wgt * d2);
    add(3, m0);
    add(4, m1);
    add(5, m2);
  }
}

void RotorModel::acceleration_response(const RotorState& x, const RotorInput& in, RotorAccelerationResponse& r) const {
  const int N = p_.n_blades;
  r.flap.setZero();
  if (p_.options.load_form == LoadForm::individual_blades) {
    const double ca = std::cos(in.azimuth), sa = std::sin(in.azimuth);
    for (int k = 0; k < N; ++k) {
      const double cp = ca * blade_cos_[k] - sa * blade_sin_[k];
      const double sp = sa * blade_cos_[k] + ca * blade_sin_[k];
      double sb, cb;
      sincos_small(x.beta[k], sb, cb);  // as RotorModel::evaluate
      accel_blade(cp, sp, cb, sb, k, r);
    }
    r.rank = N;
  } else {
    AccelLoadSums sums{};
    const int Np = p_.options.n_azimuth;
    double q0[6] = {}, qc[6] = {}, qs[6] = {};
    auto station = [&](int j) {
      const double cp = station_cos_[j], sp = station_sin_[j];
      const double beta = x.beta[0] + x.beta[1] * cp + x.beta[2] * sp;
      double sb, cb;
      sincos_small(beta, sb, cb);
      return accel_station(cp, sp, cb, sb);
    };
    for (int j = 0; j < Np; ++j) {
      const AccelStation st = station(j);
      const double cp = station_cos_[j], sp = station_sin_[j];
      for (int c = 0; c < 6; ++c) {
        q0[c] += st.dQ[c] / Np;
        qc[c] += 2.0 * st.dQ[c] * cp / Np;
        qs[c] += 2.0 * st.dQ[c] * sp / Np;
      }
    }
    for (int c = 0; c < 6; ++c) {
      r.flap(0, c) = q0[c];
      r.flap(1, c) = qc[c];
      r.flap(2, c) = qs[c];
    }
    const double wgt = static_cast<double>(N) / Np;
    for (int j = 0; j < Np; ++j) {
      const AccelStation st = station(j);
      const double cp = station_cos_[j], sp = station_sin_[j];
      double dbdd[kAccelColumns] = {};
      for (int c = 0; c < 6; ++c) dbdd[c] = q0[c] + qc[c] * cp + qs[c] * sp;
      accel_add_load(st, dbdd, wgt, sums);
    }
    r.rank = 6;
    for (int j = 0; j < 6; ++j) {
      r.u.col(j) = Eigen::Matrix<double, 6, 1>::Unit(j);
      for (int c = 0; c < 6; ++c) r.g(c, j) = sums.row[j][c];
    }
  }
}

void RotorModel::accel_blade(double cp, double sp, double cb, double sb, int k, RotorAccelerationResponse& r) const {
  // An individual blade's flap acceleration responds to the hub inputs a by the row dQ, and its
  // hub loads by u g^T a with g = S_beta dQ + int m r dr dG (the shear -n g^T, its moment about the
  // hub e e_r x (-n) g^T = -e cb q g^T): a rank-one term per blade. With q = e_r x e_y = (-s sp, 0,
  // -cp) = dG/d omega_dot_s and n = (sb cp, cb, -s sb sp) = d f_n / d specific_force_s,
  // dQ = -(I_beta_a q, S_beta n) / I_beta and g = ((int m r dr - S_beta I_beta_a / I_beta) q, -S_beta^2 / I_beta n).
  const double s = p_.sense, e = p_.hinge_offset;
  const double ka = accel_terms_.ka, ks = accel_terms_.ks, c1 = accel_terms_.c1, c2 = accel_terms_.c2;
  const double q0 = -s * sp, q2 = -cp;
  const double n0 = sb * cp, n1 = cb, n2 = -s * sb * sp;
  r.flap(k, 0) = -ka * q0;
  r.flap(k, 1) = 0.0;
  r.flap(k, 2) = -ka * q2;
  r.flap(k, 3) = -ks * n0;
  r.flap(k, 4) = -ks * n1;
  r.flap(k, 5) = -ks * n2;
  double* g = r.g.col(k).data();
  g[0] = c1 * q0;
  g[1] = 0.0;
  g[2] = c1 * q2;
  g[3] = -c2 * n0;
  g[4] = -c2 * n1;
  g[5] = -c2 * n2;
  const double ecb = e * cb;
  double* u = r.u.col(k).data();
  u[0] = -n0;
  u[1] = -n1;
  u[2] = -n2;
  u[3] = -ecb * q0;
  u[4] = 0.0;
  u[5] = -ecb * q2;
}

}  // namespace fdyn
