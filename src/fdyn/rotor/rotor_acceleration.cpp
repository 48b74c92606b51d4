//! Linear response of the rotor to the hub's acceleration (declared in rotor.hpp): the part of the
//! flap equation (eq. 3) and of the hub loads driven by the shaft's angular acceleration and the
//! hub's specific force. RotorModel::evaluate() is affine in these two inputs (the aerodynamic
//! loads depend on the flap state and the velocities only), so this matrix lets a vehicle solve the
//! algebraic coupling "rotor loads <-> body acceleration" exactly with one rotor evaluation.
#include "fdyn/rotor/rotor.hpp"

#include <cmath>

namespace fdyn {

void RotorModel::acceleration_response(const RotorState& x, const RotorInput& in, RotorAccelerationResponse& r) const {
  using Row6 = Eigen::Matrix<double, 1, 6>;
  const int N = p_.n_blades;
  const double s = p_.sense, e = p_.hinge_offset;
  const BladeInertia& I = inertia_;
  const double sa_axis = I.s_beta + e * I.mass;  // int m r dr (as in evaluate)
  r.load.setZero();
  r.flap.setZero();
  // Columns: [omega_dot_s (3), specific_force_s (3)]. Per blade station, with the same kinematics as
  // evaluate(): G = -s wdot_x sin psi - wdot_z cos psi (+ terms in omega, not acceleration),
  // f_n = f . n, beta_ddot = (... - S_beta f_n - I_beta_a G) / I_beta, hub shear -(S_beta beta_ddot
  // + int m r dr G) n, hinge moment e e_r x shear.
  struct Station {
    Vec3 er, n;
    Row6 dG, dQ;
  };
  auto station = [&](double cp, double sp, double beta) {
    Station st;
    const double cb = std::cos(beta), sb = std::sin(beta);
    st.er = Vec3(-cp, 0.0, s * sp);
    st.n = -sb * st.er + cb * Vec3::UnitY();
    st.dG << -s * sp, 0.0, -cp, 0.0, 0.0, 0.0;
    Row6 dfn;
    dfn << 0.0, 0.0, 0.0, st.n.x(), st.n.y(), st.n.z();
    st.dQ = -(I.s_beta * dfn + I.i_beta_a * st.dG) / I.i_beta;
    return st;
  };
  auto add_load = [&](const Station& st, const Row6& dbdd, double wgt) {
    const Eigen::Matrix<double, 3, 6> dF = -st.n * (I.s_beta * dbdd + sa_axis * st.dG);
    r.load.topRows<3>() += wgt * dF;
    for (int c = 0; c < 6; ++c) r.load.block<3, 1>(3, c) += wgt * e * st.er.cross(Vec3(dF.col(c)));
  };
  if (p_.options.load_form == LoadForm::individual_blades) {
    const double ca = std::cos(in.azimuth), sa = std::sin(in.azimuth);
    for (int k = 0; k < N; ++k) {
      const double cp = ca * blade_cos_[k] - sa * blade_sin_[k];
      const double sp = sa * blade_cos_[k] + ca * blade_sin_[k];
      const Station st = station(cp, sp, x.beta[k]);
      r.flap.row(k) = st.dQ;
      add_load(st, st.dQ, 1.0);
    }
  } else {
    const int Np = p_.options.n_azimuth;
    Row6 q0 = Row6::Zero(), qc = Row6::Zero(), qs = Row6::Zero();
    for (int j = 0; j < Np; ++j) {
      const double cp = station_cos_[j], sp = station_sin_[j];
      const Station st = station(cp, sp, x.beta[0] + x.beta[1] * cp + x.beta[2] * sp);
      q0 += st.dQ / Np;
      qc += 2.0 * st.dQ * cp / Np;
      qs += 2.0 * st.dQ * sp / Np;
    }
    r.flap.row(0) = q0;
    r.flap.row(1) = qc;
    r.flap.row(2) = qs;
    const double wgt = static_cast<double>(N) / Np;
    for (int j = 0; j < Np; ++j) {
      const double cp = station_cos_[j], sp = station_sin_[j];
      const Station st = station(cp, sp, x.beta[0] + x.beta[1] * cp + x.beta[2] * sp);
      add_load(st, q0 + qc * cp + qs * sp, wgt);
    }
  }
}

}  // namespace fdyn
