//! Blade-element rotor: model set-up, the evaluation (flapping, hub loads, inflow dynamics; see
//! rotor.hpp). The blade loads are in rotor_blade.cpp, the acceleration response in
//! rotor_acceleration.cpp, the rotor file in rotor_config.cpp.
#include "fdyn/rotor/rotor.hpp"
#include "fdyn/rotor/rotor_internal.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <type_traits>

#include "fdyn/math/fast_trig.hpp"
#include "fdyn/math/rotation.hpp"
#include "fdyn/rotor/section_lookup.hpp"

namespace fdyn {

namespace {
// Pitt-Peters apparent-mass terms (Pitt & Peters 1981; Peters & HaQuang 1988): 8/(3 pi), 16/(45 pi).
constexpr double kPPMass0 = 8.0 / (3.0 * kPi);
constexpr double kPPMass1 = 16.0 / (45.0 * kPi);
// Pitt-Peters skewed-wake coupling coefficient 15 pi / 64 (same references).
constexpr double kPPSkew = 15.0 * kPi / 64.0;
// Floor of the momentum mass-flow parameter used in the inflow time constants: avoids an infinite
// time constant at zero thrust in hover (typical hover inflow ratio is 0.05-0.08).
constexpr double kMassFlowFloor = 0.02;
// Sea-level standard density for the reported Lock number (ISA).
constexpr double kRhoSeaLevel = 1.225;
// Quadrature points used for the blade mass integrals and the solidity integral (Simpson).
constexpr int kMassIntegralPoints = 2001;

// sin and cos of the wake skew angle chi = atan2(mu, lambda) from vt = sqrt(mu^2 + lambda^2):
// mu / vt and lambda / vt (chi = 0 when vt = 0, as atan2(0, 0)).
void skew_sin_cos(double mu, double lam, double vt, double& s, double& c) {
  if (vt > 0.0) {
    s = mu / vt;
    c = lam / vt;
  } else {
    s = 0.0;
    c = 1.0;
  }
}

void gauss_legendre(int n, double* x, double* w) {
  // Nodes/weights on [-1, 1] by Newton iteration on P_n (Golub-Welsch not needed for n <= 64).
  for (int i = 0; i < n; ++i) {
    double z = std::cos(kPi * (i + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      if (n == 1) p1 = z, p0 = 1.0;
      dp = n * (z * p1 - p0) / (z * z - 1.0);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-15) break;
    }
    x[i] = -z;
    w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
  }
}

template <class F>
double simpson(F f, double a, double b) {
  const int n = kMassIntegralPoints - 1;  // even
  const double h = (b - a) / n;
  double s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
  return s * h / 3.0;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// ---------------------------------------------------------------------------------------------
RotorModel::RotorModel(RotorParams p) : p_(std::move(p)) { init(); }

void RotorModel::init(bool build_lookup) {
  auto bad = [&](const std::string& what) { throw std::invalid_argument("rotor '" + p_.name + "': " + what); };
  if (p_.n_blades < 1 || p_.n_blades > kRotorMaxBlades) bad("number of blades must be 1.." + std::to_string(kRotorMaxBlades));
  if (!(p_.radius > 0.0)) bad("radius must be > 0");
  if (!(p_.hinge_offset >= 0.0 && p_.hinge_offset < 0.5 * p_.radius)) bad("hinge offset must be in [0, R/2)");
  if (!(p_.root_cutout >= p_.hinge_offset && p_.root_cutout < 0.9 * p_.radius))
    bad("root cutout must be in [hinge offset, 0.9 R)");
  if (p_.sense != 1 && p_.sense != -1) bad("sense must be +1 or -1");
  if (!(p_.omega_nominal > 0.0)) bad("rotor speed must be > 0");
  if (!p_.airfoil) bad("no airfoil");
  if (p_.chord.empty() || p_.twist.empty() || p_.mass_per_length.empty()) bad("chord, twist and mass per length are required");
  if (std::abs(p_.delta3) >= deg2rad(80.0)) bad("|delta3| must be < 80 deg");
  if (!(p_.flap_spring >= 0.0)) bad("flap spring must be >= 0");
  if (!(p_.induced_factor > 0.5 && p_.induced_factor < 2.0)) bad("induced_factor must be in (0.5, 2)");
  const auto& o = p_.options;
  if (o.n_radial < 2 || o.n_radial > kRotorMaxElements) bad("n_radial must be 2.." + std::to_string(kRotorMaxElements));
  if (o.n_azimuth < 4 || o.n_azimuth > kMaxAzimuth) bad("n_azimuth must be 4..360");
  const double R = p_.radius, e = p_.hinge_offset;
  for (double x = 0.0; x <= 1.0; x += 0.01) {
    if (!(p_.chord(x) > 0.0)) bad("chord must be > 0 over 0..R");
    if (!(p_.mass_per_length(x) > 0.0)) bad("mass per length must be > 0");
  }

  // Solidity: sigma = N int_0^R c dr / (pi R^2)  (= N c / (pi R) for a constant chord).
  solidity_ = p_.n_blades * simpson([&](double r) { return p_.chord(r / R); }, 0.0, R) / (kPi * R * R);

  // Blade mass integrals about the flap hinge (eq. 3), from the hinge to the tip.
  auto m = [&](double r) { return p_.mass_per_length(r / R); };
  inertia_.mass = simpson(m, e, R);
  inertia_.i_beta = simpson([&](double r) { return m(r) * (r - e) * (r - e); }, e, R);
  inertia_.i_beta_a = simpson([&](double r) { return m(r) * r * (r - e); }, e, R);
  inertia_.s_beta = simpson([&](double r) { return m(r) * (r - e); }, e, R);
  inertia_.nu2 = flap_nu2(p_.omega_nominal);
  inertia_.lock_number = kRhoSeaLevel * p_.airfoil->lift_slope() * p_.chord(0.75) * std::pow(R, 4) / inertia_.i_beta;
  k_delta3_ = std::tan(p_.delta3);
  {
    const BladeInertia& I = inertia_;
    AccelTerms& a = accel_terms_;
    a.ka = I.i_beta_a / I.i_beta;
    a.ks = I.s_beta / I.i_beta;
    a.c1 = (I.s_beta + e * I.mass) - I.s_beta * a.ka;
    a.c2 = I.s_beta * a.ks;
  }

  // Radial Gauss-Legendre quadrature on [r0, R] with per-element constants.
  n_el_ = o.n_radial;
  double xg[kRotorMaxElements], wg[kRotorMaxElements];
  gauss_legendre(n_el_, xg, wg);
  const double r0 = p_.root_cutout, half = 0.5 * (R - r0), mid = 0.5 * (R + r0);
  const double tw07 = p_.twist(0.7);
  for (int k = 0; k < n_el_; ++k) {
    Element& el = el_[k];
    el.r = mid + half * xg[k];
    el.rho = el.r - e;
    el.rbar = el.r / R;
    const double c = p_.chord(el.rbar);
    el.half_c_w = 0.5 * c * half * wg[k];
    el.twist = p_.twist(el.rbar) - tw07;
    el.sigma_local = p_.n_blades * c / (kPi * R);
  }
  for (int k = 0; k < kPaddedElements; ++k) {
    const Element& el = el_[std::min(k, n_el_ - 1)];
    el_soa_.r[k] = el.r;
    el_soa_.rho[k] = el.rho;
    el_soa_.rbar[k] = el.rbar;
    el_soa_.half_c_w[k] = k < n_el_ ? el.half_c_w : 0.0;
    el_soa_.twist[k] = el.twist;
  }
  for (int k = 0; k < p_.n_blades; ++k) {
    blade_cos_[k] = std::cos(2.0 * kPi * k / p_.n_blades);
    blade_sin_[k] = std::sin(2.0 * kPi * k / p_.n_blades);
  }
  for (int j = 0; j < o.n_azimuth; ++j) {
    station_cos_[j] = std::cos(2.0 * kPi * j / o.n_azimuth);
    station_sin_[j] = std::sin(2.0 * kPi * j / o.n_azimuth);
  }
  if (build_lookup) {
    lookup_.build(*p_.airfoil);
    simd_level_ = best_simd_level();
    kernel_ = rotor_detail::blade_kernel(simd_level_);
    blade_pass_ = rotor_detail::blade_pass(simd_level_);
  }
}

// Copies keep the airfoil, so the airfoil lookup is copied rather than rebuilt.
RotorModel RotorModel::with_options(const RotorOptions& o) const {
  RotorModel m = *this;
  m.p_.options = o;
  m.init(false);
  return m;
}
RotorModel RotorModel::with_simd_level(rotor_detail::SimdLevel level) const {
  RotorModel m = *this;
  m.simd_level_ = simd_level_available(level) ? level : rotor_detail::SimdLevel::baseline;
  m.kernel_ = rotor_detail::blade_kernel(m.simd_level_);
  if (m.blade_pass_) m.blade_pass_ = rotor_detail::blade_pass(m.simd_level_);
  return m;
}
RotorModel RotorModel::with_blade_pass(bool on) const {
  RotorModel m = *this;
  m.blade_pass_ = on ? rotor_detail::blade_pass(m.simd_level_) : nullptr;
  return m;
}
RotorModel RotorModel::with_sense(int sense) const {
  RotorModel m = *this;
  m.p_.sense = sense;
  m.init(false);
  return m;
}

double RotorModel::flap_nu2(double omega) const {
  const double w2 = std::max(omega * omega, 1e-12);
  return 1.0 + p_.hinge_offset * inertia_.s_beta / inertia_.i_beta + p_.flap_spring / (inertia_.i_beta * w2);
}

int RotorModel::n_inflow() const {
  switch (p_.options.inflow) {
    case InflowModel::uniform:
    case InflowModel::drees:
    case InflowModel::paper: return 1;
    case InflowModel::pitt_peters: return 3;
    case InflowModel::bemt: return 0;
  }
  return 0;
}
void RotorModel::pack(const RotorState& s, double* x) const {
  const int nf = n_flap();
  for (int i = 0; i < nf; ++i) {
    x[i] = s.beta[i];
    x[nf + i] = s.beta_dot[i];
  }
  for (int i = 0; i < n_inflow(); ++i) x[2 * nf + i] = s.inflow[i];
}
void RotorModel::unpack(const double* x, RotorState& s) const {
  s = RotorState{};
  const int nf = n_flap();
  for (int i = 0; i < nf; ++i) {
    s.beta[i] = x[i];
    s.beta_dot[i] = x[nf + i];
  }
  for (int i = 0; i < n_inflow(); ++i) s.inflow[i] = x[2 * nf + i];
}
std::string RotorModel::state_name(int i) const {
  const int nf = n_flap();
  const bool ind = p_.options.load_form == LoadForm::individual_blades;
  static const char* harm[3] = {"beta_0", "beta_1c", "beta_1s"};
  static const char* infl[3] = {"lambda_0", "lambda_1s", "lambda_1c"};
  if (i < nf) return ind ? "beta_" + std::to_string(i) : std::string(harm[i]);
  if (i < 2 * nf) return ind ? "beta_dot_" + std::to_string(i - nf) : std::string(harm[i - nf]) + "_dot";
  if (i < state_size()) return infl[i - 2 * nf];
  throw std::out_of_range("rotor state index");
}

RotorState RotorModel::initial_state(const RotorInput& in) const {
  RotorState s;
  // Linear hover estimate CT = sigma a / 2 (theta_0.75/3 - lambda/2) with lambda = sqrt(CT/2).
  const double a = p_.airfoil->lift_slope();
  const double th = in.collective - p_.airfoil->zero_lift_angle();
  const double sa = solidity_ * a;
  const double lam = (sa / 16.0) * (std::sqrt(1.0 + 64.0 * std::abs(th) / (3.0 * sa)) - 1.0);
  const double li = std::copysign(std::max(lam, 1e-3), th);
  if (n_inflow() > 0) s.inflow[0] = li;
  // Coning from the Lock number: beta_0 ~ gamma (theta/8 - lambda/6).
  const double b0 = inertia_.lock_number * (th / 8.0 - li / 6.0) / flap_nu2(in.omega > 0 ? in.omega : p_.omega_nominal);
  if (p_.options.load_form == LoadForm::individual_blades) {
    for (int k = 0; k < p_.n_blades; ++k) s.beta[k] = b0;
  } else {
    s.beta[0] = b0;
  }
  return s;
}

void RotorModel::evaluate(const RotorState& x, const RotorInput& in, RotorState& xdot, RotorLoads& L,
                          RotorAccelerationResponse* accel) const {
  xdot = RotorState{};
  L = RotorLoads{};
  const double W = in.omega;
  if (!(W > 0.0) || !(in.density >= 0.0)) {
    // Stopped rotor: no aerodynamic model; flapping held.
    if (accel) acceleration_response(x, in, *accel);
    return;
  }
  // The acceleration response of the individual blades is filled in the blade loop below.
  const bool accel_blades = accel && p_.options.load_form == LoadForm::individual_blades;
  if (accel_blades) {
    accel->flap.setZero();
    accel->rank = p_.n_blades;
  } else if (accel) {
    acceleration_response(x, in, *accel);
  }
  const int N = p_.n_blades;
  const double s = p_.sense, R = p_.radius, e = p_.hinge_offset, vtip = W * R;
  const auto& o = p_.options;
  const BladeInertia& I = inertia_;
  const double norm_t = std::max(in.density, 1e-9) * disk_area() * vtip * vtip;  // rho A (Omega R)^2

  // Operating condition.
  const Vec3& V = in.v_air_s;
  const double v_inplane = std::sqrt(V.x() * V.x() + V.z() * V.z());
  const double mu = v_inplane / vtip, lambda_c = V.y() / vtip;
  // Azimuth of the downstream direction (wind axes for Drees / Pitt-Peters): e_r(psi0) = -V_inplane/|V|.
  double c0 = 1.0, s0 = 0.0;
  if (v_inplane > 1e-9) {
    c0 = V.x() / v_inplane;
    s0 = -s * V.z() / v_inplane;
  }
  InflowField fld;
  double l0 = 0.0;
  double paper_factor = 1.0;  // extra induced factor of the `paper` inflow (tip loss)
  switch (o.inflow) {
    case InflowModel::uniform:
      l0 = x.inflow[0];
      fld.l0 = l0;
      break;
    case InflowModel::drees: {
      l0 = x.inflow[0];
      fld.l0 = l0;
      const double lam = lambda_c + l0;
      // Wake skew angle chi = atan2(mu, lambda) (eq. 15), 0 in axial flow, by its sine and cosine.
      double sc, cc;
      skew_sin_cos(mu, lam, std::sqrt(mu * mu + lam * lam), sc, cc);
      // eq. 15; kx -> 0 as chi -> 0 (the limit of the formula), bounded for chi -> 180 deg.
      const double kx = sc > 1e-6 ? std::clamp((4.0 / 3.0) * (1.0 - cc - 1.8 * mu * mu) / sc, -2.0, 2.0) : 0.0;
      const double ky = -2.0 * mu;
      fld.lc = l0 * (kx * c0 - ky * s0);
      fld.ls = l0 * (kx * s0 + ky * c0);
      break;
    }
    case InflowModel::paper: {
      // Drees gradients weighted by w(mu), tip-loss factor by 1 - w(mu); the element velocities
      // carry induced_factor (kind in blade_loads), so the field holds the extra factor only.
      l0 = x.inflow[0];
      const double wgt = paper_inflow_blend(mu);
      const double lam = lambda_c + l0;
      const double vt = std::sqrt(mu * mu + lam * lam);
      const double k_tip = o.tip_loss ? tip_loss_induced_factor(2.0 * l0 * vt, N) : 1.0;
      paper_factor = 1.0 + (1.0 - wgt) * (k_tip - 1.0);
      double sc, cc;  // of the wake skew angle, as for drees
      skew_sin_cos(mu, lam, vt, sc, cc);
      const double kx = sc > 1e-6 ? std::clamp((4.0 / 3.0) * (1.0 - cc - 1.8 * mu * mu) / sc, -2.0, 2.0) : 0.0;
      const double ky = -2.0 * mu;
      fld.l0 = paper_factor * l0;
      fld.lc = paper_factor * wgt * l0 * (kx * c0 - ky * s0);
      fld.ls = paper_factor * wgt * l0 * (kx * s0 + ky * c0);
      break;
    }
    case InflowModel::pitt_peters:
      l0 = x.inflow[0];
      fld.l0 = l0;
      fld.ls = x.inflow[1];
      fld.lc = x.inflow[2];
      break;
    case InflowModel::bemt:
      fld.bemt = true;
      fld.lambda_c = lambda_c;
      fld.a = p_.airfoil->lift_slope();
      fld.alpha0 = p_.airfoil->zero_lift_angle();
      break;
  }

  // Shaft-motion flap forcing per unit radius (derivation in README.md):
  // G(psi) = -s wdot_x sin psi - wdot_z cos psi + 2 Omega (-s w_x cos psi + w_z sin psi).
  const Vec3& w = in.omega_s;
  const Vec3& wd = in.omega_dot_s;
  const Vec3& fsp = in.specific_force_s;
  // Blade mass moment about the rotor axis (hinge to tip): int m r dr = int m (rho + e) dr.
  const double sa_axis = I.s_beta + e * I.mass;  // int m r dr = int m (rho + e) dr

  Vec3 F = Vec3::Zero(), M = Vec3::Zero();
  double thrust_aero = 0.0, m_c = 0.0, m_s = 0.0, torque = 0.0;
  int evals = 0;

  // Per-blade terms in components. With the blade's azimuth (cp, sp) and flap angle (cb, sb), in
  // shaft axes: e_r = (-cp, 0, s sp), e_t = (sp, 0, s cp), n = -sb e_r + cb e_y = (sb cp, cb, -s sb sp),
  // b = cb e_r + sb e_y = (-cb cp, sb, s cb sp); e_r x e_t = s e_y and e_r x e_y = (-s sp, 0, -cp).
  const double wd_sx = s * wd.x(), wd_z = wd.z();
  const double w2_sx = 2.0 * W * s * w.x(), w2_z = 2.0 * W * w.z();
  const double cf_s = W * W * e * I.s_beta, cf_i = W * W * I.i_beta;  // centrifugal restoring moment
  const double cr_m = W * W * I.mass * e, cr_s = W * W * I.s_beta;     // centrifugal force at the hinge
  auto flap_accel = [&](const BladeTrig& tr, double beta, const BladeResult& br, double& G_out) {
    const double cp = tr.cp, sp = tr.sp, cb = tr.cb, sb = tr.sb;
    const double G = -wd_sx * sp - wd_z * cp + (-w2_sx * cp + w2_z * sp);
    const double f_n = (fsp.x() * cp - s * fsp.z() * sp) * sb + fsp.y() * cb;  // f . n
    G_out = G;
    return (br.m_flap - p_.flap_spring * (beta - p_.precone) - I.s_beta * f_n - I.i_beta_a * G -
            sb * (cf_s + cf_i * cb)) / I.i_beta;
  };
  // Accumulates the hub force/moment of one blade (weight = number of blades it represents): the
  // aerodynamic force ft e_t + fn n + fb b, the blade's inertial shear from flapping and shaft motion
  // -(S_beta beta_ddot + int m r dr G) n and the centrifugal force at the hinge along e_r, together
  // ft e_t + a_r e_r + a_y e_y; the moment e e_r x F + s m_lag n - s K (beta - beta_p) e_t.
  auto add_blade = [&](const BladeTrig& tr, double beta, double beta_ddot, double G, const BladeResult& br,
                       double wgt) {
    const double cp = tr.cp, sp = tr.sp, cb = tr.cb, sb = tr.sb;
    const double f_nn = br.fn - (I.s_beta * beta_ddot + sa_axis * G);  // along n
    const double a_r = -f_nn * sb + br.fb * cb + (cr_m + cr_s * cb);
    const double a_y = f_nn * cb + br.fb * sb;
    const double ks = p_.flap_spring * (beta - p_.precone);
    F.x() += wgt * (br.ft * sp - a_r * cp);
    F.y() += wgt * a_y;
    F.z() += wgt * (s * (br.ft * cp + a_r * sp));
    M.x() += wgt * (s * ((br.m_lag * sb * cp - ks * sp) - e * a_y * sp));
    M.y() += wgt * (s * (e * br.ft + br.m_lag * cb));
    M.z() += wgt * (-e * a_y * cp - br.m_lag * sb * sp - ks * cp);
    thrust_aero += wgt * (br.fn * cb + br.fb * sb);
    m_c += wgt * br.m_rt * cp;
    m_s += wgt * br.m_rt * sp;
    torque += wgt * br.q_shaft;
  };

  if (o.load_form == LoadForm::individual_blades) {
    double b0 = 0.0, b1c = 0.0, b1s = 0.0;
    const double ca = std::cos(in.azimuth), sa = std::sin(in.azimuth);
    BladeTrig trs[kRotorMaxBlades];
    for (int k = 0; k < N; ++k) {
      // psi_k = azimuth + 2 pi k / N by rotation with the precomputed blade spacing.
      BladeTrig& tr = trs[k];
      tr.cp = ca * blade_cos_[k] - sa * blade_sin_[k];
      tr.sp = sa * blade_cos_[k] + ca * blade_sin_[k];
      sincos_small(x.beta[k], tr.sb, tr.cb);
    }
    if (blade_pass_ && kernel_applies(fld)) {
      // All blades in one pass, one per lane (blade_kernel.hpp): the operations of blade_input, the
      // element kernel, flap_accel, add_blade and accel_blade below, blade by blade the same results.
      static_assert(kRotorMaxBlades <= rotor_detail::kPassBlades);
      rotor_detail::BladePassRotor pr;
      pr.s = s;
      pr.e = e;
      pr.neg_wx = -w.x();
      pr.s_wz = s * w.z();
      pr.wx = w.x();
      pr.wy = w.y();
      pr.Vx = V.x();
      pr.Vy = V.y();
      pr.s_Vz = s * V.z();
      pr.se_wy = s * e * w.y();
      pr.W_e = W * e;
      pr.s_e = s * e;
      pr.neg_s = -s;
      pr.W = W;
      pr.collective = in.collective;
      pr.cyclic_cos = in.cyclic_cos;
      pr.cyclic_sin = in.cyclic_sin;
      pr.k_delta3 = k_delta3_;
      pr.l0 = fld.l0;
      pr.lc = fld.lc;
      pr.ls = fld.ls;
      pr.kind = p_.induced_factor * vtip;
      pr.rho_air = in.density;
      pr.radial_drag = o.radial_drag;
      pr.neg_wd_sx = -wd_sx;
      pr.wd_z = wd_z;
      pr.neg_w2_sx = -w2_sx;
      pr.w2_z = w2_z;
      pr.fx = fsp.x();
      pr.s_fz = s * fsp.z();
      pr.fy = fsp.y();
      pr.flap_spring = p_.flap_spring;
      pr.precone = p_.precone;
      pr.s_beta = I.s_beta;
      pr.i_beta_a = I.i_beta_a;
      pr.i_beta = I.i_beta;
      pr.cf_s = cf_s;
      pr.cf_i = cf_i;
      pr.sa_axis = sa_axis;
      pr.cr_m = cr_m;
      pr.cr_s = cr_s;
      pr.neg_e = -e;
      pr.accel = accel_blades;
      pr.neg_ka = -accel_terms_.ka;
      pr.neg_ks = -accel_terms_.ks;
      pr.c1 = accel_terms_.c1;
      pr.neg_c2 = -accel_terms_.c2;
      rotor_detail::BladePassBlades bl{};
      for (int k = 0; k < N; ++k) {
        bl.cp[k] = trs[k].cp;
        bl.sp[k] = trs[k].sp;
        bl.cb[k] = trs[k].cb;
        bl.sb[k] = trs[k].sb;
        bl.beta[k] = x.beta[k];
        bl.beta_dot[k] = x.beta_dot[k];
      }
      rotor_detail::BladePassOut po;
      blade_pass_(el_soa_, n_el_, lookup_.grid_nodes(), pr, bl, N, po);
      for (int k = 0; k < N; ++k) {  // the sums in blade order, as add_blade
        evals += n_el_;
        xdot.beta[k] = x.beta_dot[k];
        xdot.beta_dot[k] = po.beta_ddot[k];
        for (int j = 0; j < 3; ++j) {
          F[j] += po.force[j][k];
          M[j] += po.moment[j][k];
        }
        thrust_aero += po.thrust_aero[k];
        m_c += po.m_c[k];
        m_s += po.m_s[k];
        torque += po.torque[k];
        if (accel_blades)
          for (int c = 0; c < 6; ++c) {
            accel->flap(k, c) = po.flap[c][k];
            accel->u(c, k) = po.u[c][k];
            accel->g(c, k) = po.g[c][k];
          }
        b0 += x.beta[k] / N;
        b1c += 2.0 * x.beta[k] * trs[k].cp / N;
        b1s += 2.0 * x.beta[k] * trs[k].sp / N;
      }
    } else {
      for (int k = 0; k < N; ++k) {
        const BladeTrig& tr = trs[k];
        if (accel_blades) accel_blade(tr.cp, tr.sp, tr.cb, tr.sb, k, *accel);
        BladeResult br{};
        blade_loads(in, tr, x.beta[k], x.beta_dot[k], fld, br);
        evals += n_el_;
        double G = 0.0;
        const double bdd = flap_accel(tr, x.beta[k], br, G);
        xdot.beta[k] = x.beta_dot[k];
        xdot.beta_dot[k] = bdd;
        add_blade(tr, x.beta[k], bdd, G, br, 1.0);
        b0 += x.beta[k] / N;
        b1c += 2.0 * x.beta[k] * tr.cp / N;
        b1s += 2.0 * x.beta[k] * tr.sp / N;
      }
    }
    L.a0 = b0;
    if (N >= 3) {
      L.a1 = -b1c;
      L.b1 = -b1s;
    }
  } else {
    const int Np = o.n_azimuth;
    const double b0 = x.beta[0], b1c = x.beta[1], b1s = x.beta[2];
    const double d0 = x.beta_dot[0], d1c = x.beta_dot[1], d1s = x.beta_dot[2];
    double q0 = 0.0, qc = 0.0, qs = 0.0;
    // Pass 1: aerodynamic loads at each station, harmonics of the flap acceleration.
    BladeResult brs[kMaxAzimuth];
    BladeTrig trs[kMaxAzimuth];
    double Gs[kMaxAzimuth];
    for (int j = 0; j < Np; ++j) {
      const double cp = station_cos_[j], sp = station_sin_[j];
      const double beta = b0 + b1c * cp + b1s * sp;
      const double bdot = d0 + (d1c + W * b1s) * cp + (d1s - W * b1c) * sp;
      BladeTrig& tr = trs[j];
      tr.cp = cp;
      tr.sp = sp;
      sincos_small(beta, tr.sb, tr.cb);
      blade_loads(in, tr, beta, bdot, fld, brs[j]);
      evals += n_el_;
      const double Q = flap_accel(tr, beta, brs[j], Gs[j]);
      q0 += Q / Np;
      qc += 2.0 * Q * cp / Np;
      qs += 2.0 * Q * sp / Np;
    }
    // Multi-blade (harmonic) flap equations of the average blade.
    const double dd0 = q0;
    const double dd1c = qc - 2.0 * W * d1s + W * W * b1c;
    const double dd1s = qs + 2.0 * W * d1c + W * W * b1s;
    xdot.beta[0] = d0;
    xdot.beta[1] = d1c;
    xdot.beta[2] = d1s;
    xdot.beta_dot[0] = dd0;
    xdot.beta_dot[1] = dd1c;
    xdot.beta_dot[2] = dd1s;
    // Pass 2: hub loads (eqs. 19-24) with the flap acceleration of the harmonic motion.
    const double wgt = static_cast<double>(N) / Np;
    for (int j = 0; j < Np; ++j) {
      const double cp = trs[j].cp, sp = trs[j].sp;
      const double beta = b0 + b1c * cp + b1s * sp;
      const double bdd = dd0 + (dd1c + 2.0 * W * d1s - W * W * b1c) * cp + (dd1s - 2.0 * W * d1c - W * W * b1s) * sp;
      add_blade(trs[j], beta, bdd, Gs[j], brs[j], wgt);
    }
    L.a0 = b0;
    L.a1 = -b1c;
    L.b1 = -b1s;
  }

  // Loads and coefficients.
  L.force_s = F;
  L.moment_s = M;
  L.thrust = F.y();
  L.torque = torque;
  L.power = torque * W;
  L.h_force = -F.x();
  L.side_force = s * F.z();
  L.pitch_moment = m_c;
  L.roll_moment = m_s;
  L.ct = thrust_aero / norm_t;
  L.cq = torque / (norm_t * R);
  L.mu = mu;
  L.lambda_c = lambda_c;
  L.element_evaluations = evals;
  L.cm_coef = m_c / (norm_t * R);
  L.cl_coef = m_s / (norm_t * R);

  // Inflow dynamics.
  switch (o.inflow) {
    case InflowModel::uniform:
    case InflowModel::drees:
    case InflowModel::paper: {
      const double target = solve_glauert_inflow(L.ct, mu, lambda_c, l0);  // warm start: the state
      // Time constant of the Pitt-Peters mean mode: tau = (8/(3 pi)) / (2 Omega V_T).
      const double vt = std::max(std::sqrt(mu * mu + (lambda_c + l0) * (lambda_c + l0)), kMassFlowFloor);
      xdot.inflow[0] = W * 2.0 * vt / kPPMass0 * (target - l0);
      L.lambda_i = l0 * p_.induced_factor * paper_factor;
      break;
    }
    case InflowModel::pitt_peters: {
      const double lam = lambda_c + l0;
      const double vt = std::max(std::sqrt(mu * mu + lam * lam), kMassFlowFloor);
      const double vm = std::max((mu * mu + lam * (lam + l0)) / vt, kMassFlowFloor);
      double chi = std::atan2(mu, std::abs(lam));  // skew angle, limited to [0, 90 deg]
      const double X = std::tan(0.5 * chi), cc = std::cos(chi);
      // Wind-frame harmonics of states and forcing.
      const double lcw = x.inflow[2] * c0 + x.inflow[1] * s0;
      const double lsw = -x.inflow[2] * s0 + x.inflow[1] * c0;
      const double Fcw = L.cm_coef * c0 + L.cl_coef * s0;
      const double Fsw = -L.cm_coef * s0 + L.cl_coef * c0;
      // L matrix (Peters & HaQuang 1988), rows/cols (0, c): [[1/(2 vt), k X / vt], [k X / vt, 4 cc/(vm (1 + cc))]].
      const double a11 = 0.5 / vt, a13 = kPPSkew * X / vt, a33 = 4.0 * cc / (vm * (1.0 + cc));
      const double det = a11 * a33 - a13 * a13;
      // Residual r = F - L^-1 lambda computed as L^-1 (L F - lambda) to stay finite.
      const double r0 = a11 * L.ct + a13 * Fcw - l0;
      const double rc = a13 * L.ct + a33 * Fcw - lcw;
      const double rs = 4.0 / (vm * (1.0 + cc)) * Fsw - lsw;
      double i0, ic;
      if (std::abs(det) > 1e-12) {
        i0 = (a33 * r0 - a13 * rc) / det;
        ic = (-a13 * r0 + a11 * rc) / det;
      } else {
        i0 = r0 / a11;
        ic = rc / std::max(a33, 1e-6);
      }
      const double is = rs * vm * (1.0 + cc) / 4.0;
      const double d0 = W * i0 / kPPMass0, dcw = W * ic / kPPMass1, dsw = W * is / kPPMass1;
      xdot.inflow[0] = d0;
      xdot.inflow[2] = dcw * c0 - dsw * s0;  // back to disk axes (lambda_1c)
      xdot.inflow[1] = dcw * s0 + dsw * c0;  // lambda_1s
      L.lambda_i = l0 * p_.induced_factor;
      break;
    }
    case InflowModel::bemt: {
      // Report the momentum-equivalent mean induced inflow.
      L.lambda_i = solve_glauert_inflow(L.ct, mu, lambda_c);
      break;
    }
  }
  L.lambda = lambda_c + L.lambda_i;
}

// ---------------------------------------------------------------------------------------------
}  // namespace fdyn
