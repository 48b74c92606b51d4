//! Blade-element loads of one blade (RotorModel::blade_loads, declared in rotor.hpp): the element
//! velocities, the angle of attack, the section lookup and the blade sums. The common case runs in
//! the SIMD kernel of blade_kernel.hpp; BEMT, the small-angle theory and airfoils without an exact
//! grid keep the scalar loop here.
#include <algorithm>
#include <cmath>
#include <type_traits>

#include "fdyn/rotor/rotor_internal.hpp"
#include "fdyn/rotor/section_lookup.hpp"

namespace fdyn {

void RotorModel::blade_input(const RotorInput& in, const BladeTrig& tr, double beta, double beta_dot,
                             const InflowField& f, rotor_detail::BladeKernelInput& ki) const {
  const double s = p_.sense, e = p_.hinge_offset, W = in.omega, vtip = W * p_.radius;
  const double cp = tr.cp, sp = tr.sp, cb = tr.cb, sb = tr.sb;
  // Blade axes in shaft axes: e_r = (-cp, 0, s sp), e_t = (sp, 0, s cp), n = -sb e_r + cb e_y,
  // b = cb e_r + sb e_y; the projections below are written out in these components.
  const Vec3& V = in.v_air_s;
  const Vec3& w = in.omega_s;
  const double w_er = -w.x() * cp + s * w.z() * sp, w_et = w.x() * sp + s * w.z() * cp, wy = w.y();
  const double V_r = -(V.x() * cp - s * V.z() * sp);  // V . e_r
  const double V_et = V.x() * sp + s * V.z() * cp, V_n = V.y() * cb - V_r * sb, V_b = V_r * cb + V.y() * sb;
  // Element velocities, linear in rho = r - e (derivation in README.md):
  ki.T0 = V_et + s * e * wy + W * e;
  ki.T1 = s * cb * wy - s * sb * w_er + W * cb;
  ki.P0 = V_n - s * e * cb * w_et;
  ki.P1 = -s * w_et + beta_dot;
  ki.R0 = -V_b + s * e * sb * w_et;
  ki.theta_b = in.collective + in.cyclic_cos * cp + in.cyclic_sin * sp - k_delta3_ * beta;
  ki.cb = cb;
  ki.sb = sb;
  ki.e = e;
  ki.l0 = f.l0;
  ki.grad = f.lc * cp + f.ls * sp;  // per unit rbar
  ki.kind = p_.induced_factor * vtip;
  ki.rho_air = in.density;
  ki.radial_drag = p_.options.radial_drag;
}

bool RotorModel::kernel_applies(const InflowField& f) const {
  return !f.bemt && !p_.options.small_angle && lookup_.all_exact();
}

void RotorModel::blade_loads(const RotorInput& in, const BladeTrig& tr, double beta, double beta_dot,
                             const InflowField& f, BladeResult& out) const {
  rotor_detail::BladeKernelInput ki;
  blade_input(in, tr, beta, beta_dot, f, ki);
  const double vtip = in.omega * p_.radius, e = ki.e;
  const double cb = ki.cb, sb = ki.sb;
  const double T0 = ki.T0, T1 = ki.T1, P0 = ki.P0, P1 = ki.P1, R0 = ki.R0, theta_b = ki.theta_b;
  const double rho_air = ki.rho_air, inv_a = 1.0 / in.speed_of_sound;
  const rotor_detail::SectionLookup& tab = lookup_;
  const bool small = p_.options.small_angle, rdrag = p_.options.radial_drag;
  const double kind = ki.kind, grad = ki.grad;
  const Airfoil& af = *p_.airfoil;
  // BEMT: induced velocity per element first (eq. 17 with local solidity and pitch, Prandtl tip loss
  // iterated, eq. 16); the other models: l0 + gradient terms, inline.
  double vi_bemt[kRotorMaxElements];
  if (f.bemt) {
    for (int k = 0; k < n_el_; ++k) {
      const Element& el = el_[k];
      double th = theta_b + el.twist - f.alpha0, lc = f.lambda_c, sgn = 1.0;
      if (th < 0.0) { th = -th; lc = -lc; sgn = -1.0; }
      const double sa = el.sigma_local * f.a;
      double F = 1.0, lam = 0.0;
      const int iters = p_.options.tip_loss ? 4 : 1;
      for (int it = 0; it < iters; ++it) {
        const double A = sa / (16.0 * F) - 0.5 * lc;
        lam = std::sqrt(A * A + sa * th * el.rbar / (8.0 * F)) - A;
        if (p_.options.tip_loss) F = std::max(prandtl_tip_loss(p_.n_blades, el.rbar, std::max(lam, 1e-6) / el.rbar), 1e-4);
      }
      vi_bemt[k] = sgn * (lam - lc) * vtip;
    }
  }
  BladeResult r{};
  // The element loop, specialised on the options (compile-time flags: no branches in the loop).
  // Two passes: (1) element velocities and angle of attack (independent per element, so the long
  // sqrt/atan2 dependency chains of several elements overlap), (2) section lookup and load sums.
  auto loop = [&](auto kBemt, auto kSmall, auto kRadialDrag) {
    double a_ut[kRotorMaxElements], a_up[kRotorMaxElements], a_u[kRotorMaxElements], a_al[kRotorMaxElements],
        a_vi[kRotorMaxElements];
    bool a_small[kRotorMaxElements];
    if constexpr (!kBemt && !kSmall) {
      if (tab.all_exact()) {
        // The SIMD kernel (blade_kernel.hpp) for the exact-angle theory with the grid lookup: the same
        // operations as the two passes below, several elements per vector, summed in element order.
        kernel_(el_soa_, n_el_, tab.grid_nodes(), ki, r);
        return;
      }
    }
    for (int k = 0; k < n_el_; ++k) {
      const Element& el = el_[k];
      const double vi = kBemt ? vi_bemt[k] : (f.l0 + grad * el.rbar) * kind;
      const double UT = T0 + T1 * el.rho;
      const double UP = P0 + P1 * el.rho + vi * cb;
      const double U2 = UT * UT + UP * UP;
      const bool sm = kSmall && std::abs(UT) > 1e-9 * vtip;  // classical theory, also in reverse flow
      a_ut[k] = UT;
      a_up[k] = UP;
      a_u[k] = U2 < 1e-12 ? 0.0 : std::sqrt(U2);  // U = 0: element skipped
      a_vi[k] = vi;
      a_small[k] = sm;
      a_al[k] = theta_b + el.twist - (sm ? UP / UT : rotor_detail::atan2_fast(UP, UT));
    }
    // The sums: each half of the elements (rotor_detail::element_half) in element order, then the
    // two halves, as the kernels add them.
    BladeResult h[2] = {};
    const int n0 = rotor_detail::element_half(n_el_);
    for (int k = 0; k < n_el_; ++k) {
      const double U = a_u[k];
      if (U == 0.0) continue;
      const Element& el = el_[k];
      BladeResult& r = h[k < n0 ? 0 : 1];
      const double UT = a_ut[k], UP = a_up[k];
      double fn, ft, cl, cd;
      tab.eval(af, a_al[k], U * inv_a, cl, cd);
      if (kSmall && a_small[k]) {
        const double phi = UP / UT;
        const double q = rho_air * el.half_c_w * UT * UT;
        fn = q * cl;
        ft = -(q * cl * phi + q * cd);
      } else {
        const double q = rho_air * el.half_c_w * U;  // times U: 0.5 rho c U^2 dr / U
        fn = q * (cl * UT - cd * UP);
        ft = -q * (cd * UT + cl * UP);
      }
      r.fn += fn;
      r.ft += ft;
      if (kRadialDrag) r.fb += rho_air * el.half_c_w * cd * U * (R0 - a_vi[k] * sb);
      r.m_flap += el.rho * fn;
      r.m_lag += el.rho * ft;
      r.m_rt += el.r * fn;
      r.q_shaft -= (e + el.rho * cb) * ft;
    }
    r.fn = h[0].fn + h[1].fn;
    r.ft = h[0].ft + h[1].ft;
    if (kRadialDrag) r.fb = h[0].fb + h[1].fb;
    r.m_flap = h[0].m_flap + h[1].m_flap;
    r.m_lag = h[0].m_lag + h[1].m_lag;
    r.m_rt = h[0].m_rt + h[1].m_rt;
    r.q_shaft = h[0].q_shaft + h[1].q_shaft;
  };
  using T = std::true_type;
  using F = std::false_type;
  if (f.bemt) {
    if (small) { if (rdrag) loop(T{}, T{}, T{}); else loop(T{}, T{}, F{}); }
    else       { if (rdrag) loop(T{}, F{}, T{}); else loop(T{}, F{}, F{}); }
  } else {
    if (small) { if (rdrag) loop(F{}, T{}, T{}); else loop(F{}, T{}, F{}); }
    else       { if (rdrag) loop(F{}, F{}, T{}); else loop(F{}, F{}, F{}); }
  }
  out = r;
}

}  // namespace fdyn
