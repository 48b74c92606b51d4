//! Rotor physics against independent truth. Each test states its reference and tolerance.
#include "fdyn/build_info.hpp"
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "fdyn/rotor/rotor.hpp"

using namespace fdyn;

namespace {
const std::string kData = std::string(FDYN_SOURCE_DIR) + "/data/";

//! Simple analytic rotor: constant chord, linear airfoil (no stall within the test range).
RotorParams simple_rotor(double e, double mass_per_length, double cd0, double twist_deg = 0.0) {
  RotorParams p;
  p.name = "test";
  p.n_blades = 3;
  p.radius = 5.0;
  p.hinge_offset = e;
  p.root_cutout = e;
  p.chord = Table1D({0.0, 1.0}, {0.3, 0.3});
  p.twist = Table1D({0.0, 1.0}, {0.0, deg2rad(twist_deg)});
  p.mass_per_length = Table1D({0.0, 1.0}, {mass_per_length, mass_per_length});
  p.omega_nominal = 40.0;
  p.airfoil = make_linear_airfoil(5.73, 0.0, deg2rad(85.0), cd0, 0.0);  // no stall: closed forms are linear
  p.options.inflow = InflowModel::uniform;
  p.options.load_form = LoadForm::revolution_average;
  p.options.small_angle = true;
  p.options.radial_drag = false;
  p.options.n_radial = 10;
  p.options.n_azimuth = 48;
  return p;
}

RotorInput hover_input(double collective, double omega) {
  RotorInput in;
  in.omega = omega;
  in.collective = collective;
  in.density = 1.225;
  in.specific_force_s = Vec3::Zero();  // no gravity on the blades: closed forms have none
  return in;
}
}  // namespace

// Reference: closed-form blade-element-momentum hover solution (Leishman, Principles of Helicopter
// Aerodynamics, 2nd ed., eqs. 3.58-3.61; Johnson, Rotorcraft Aeromechanics, Ch. 3):
//   CT = sigma a/2 (theta/3 - lambda/2), lambda = sqrt(CT/2)
//   => lambda = sigma a/16 (sqrt(1 + 64 theta/(3 sigma a)) - 1), CQ = lambda CT + sigma cd0/8.
// With a root cutout r0 (needed: near r = 0 the inflow angle lambda/r is not small) the same integrals
// give CT = sigma a/2 [theta (1 - r0^3)/3 - lambda (1 - r0^2)/2], CQ = lambda CT + sigma cd0/8 (1 - r0^4).
// Untwisted, linear lift, uniform inflow, no tip loss, small-angle blade elements, negligible coning
// (heavy blades). Tolerance 0.1 %.
TEST(RotorPhysics, HoverClosedFormBEM) {
  RotorParams p = simple_rotor(0.0, 2000.0, 0.01);
  p.root_cutout = 0.5;  // r0 = 0.1 R
  const RotorModel m(p);
  const double sigma = m.solidity(), a = 5.73, cd0 = 0.01, r0 = 0.1;
  EXPECT_NEAR(sigma, 3 * 0.3 / (kPi * 5.0), 1e-9);
  for (double th_deg : {4.0, 8.0, 12.0}) {
    const double th = deg2rad(th_deg);
    const auto r = solve_steady(m, hover_input(th, 40.0));
    // CT = A - B lambda and lambda^2 = CT/2  =>  2 lambda^2 + B lambda - A = 0.
    const double A = sigma * a * th * (1 - r0 * r0 * r0) / 6.0, B = sigma * a * (1 - r0 * r0) / 4.0;
    const double lam = (-B + std::sqrt(B * B + 8.0 * A)) / 4.0;
    const double ct = 2.0 * lam * lam;
    const double cq = lam * ct + sigma * cd0 / 8.0 * (1 - std::pow(r0, 4));
    EXPECT_NEAR(r.loads.ct / ct, 1.0, 1e-3) << th_deg;
    EXPECT_NEAR(r.loads.cq / cq, 1.0, 1e-3) << th_deg;
    EXPECT_NEAR(r.loads.lambda / lam, 1.0, 1e-3) << th_deg;
  }
  // Exact inflow-angle elements differ from the small-angle closed form by O(phi^2): <= 3 % here.
  RotorOptions o = m.params().options;
  o.small_angle = false;
  const RotorModel mx = m.with_options(o);
  const double th = deg2rad(8.0);
  const double A = sigma * a * th * (1 - r0 * r0 * r0) / 6.0, B = sigma * a * (1 - r0 * r0) / 4.0;
  const double lam = (-B + std::sqrt(B * B + 8.0 * A)) / 4.0;
  const double ct = 2.0 * lam * lam;
  EXPECT_NEAR(solve_steady(mx, hover_input(th, 40.0)).loads.ct / ct, 1.0, 0.03);
}

// Reference: momentum theory. Induced power factor kappa = CPi / (CT^1.5/sqrt 2) >= 1 for any
// non-uniform loading, textbook hover range 1.05-1.25 (Leishman 2006, Sec. 3.3.6; Johnson 2013 Ch. 3)
// - we allow 1.0..1.3 with the 15 % root cutout. Linear airfoil with constant cd0 so that the profile
// power is exactly sigma cd0/8 (1 - r0^4) in small-angle form and CPi = CP - CP0.
TEST(RotorPhysics, BemtTipLossInducedPowerFactor) {
  RotorModel ship = RotorModel::load(kData + "rotors/paper000_rotor.yaml");
  RotorParams p = ship.params();
  p.airfoil = make_linear_airfoil(6.13, 0.0, deg2rad(25.0), 0.008, 0.0);
  p.options.inflow = InflowModel::bemt;
  p.options.tip_loss = true;
  p.options.small_angle = true;
  p.options.radial_drag = false;
  p.options.load_form = LoadForm::revolution_average;
  p.options.n_radial = 24;
  const RotorModel m(p);
  const double r0 = p.root_cutout / p.radius;
  for (double coll : {6.0, 10.0}) {
    auto in = hover_input(deg2rad(coll), p.omega_nominal);
    const auto r = solve_steady(m, in);
    const double cp0 = m.solidity() * 0.008 / 8.0 * (1.0 - std::pow(r0, 4));
    const double kappa = (r.loads.cq - cp0) / (std::pow(r.loads.ct, 1.5) / std::sqrt(2.0));
    EXPECT_GE(kappa, 1.0) << coll;
    EXPECT_LE(kappa, 1.3) << coll;
  }
}

// Reference: figure of merit of real rotors at design CT/sigma ~ 0.08-0.12 is 0.65-0.85 (Leishman 2006
// Sec. 2.10 and Fig. 2.13; XV-15 hover test FM ~ 0.75-0.8, Felker et al. NASA TM-86833). The shipped rotor
// (NACA 23012 table, exact blade elements, BEMT + Prandtl tip loss) at CT/sigma = 0.10.
TEST(RotorPhysics, ShippedRotorFigureOfMerit) {
  RotorModel ship = RotorModel::load(kData + "rotors/paper000_rotor.yaml");
  RotorOptions o = ship.params().options;
  o.inflow = InflowModel::bemt;
  o.load_form = LoadForm::revolution_average;
  o.n_radial = 20;
  const RotorModel m = ship.with_options(o);
  auto in = hover_input(0.0, ship.params().omega_nominal);
  in.specific_force_s = Vec3(0, kStandardGravity, 0);
  double lo = deg2rad(0.0), hi = deg2rad(25.0);
  RotorSteadyResult r;
  for (int i = 0; i < 40; ++i) {
    in.collective = 0.5 * (lo + hi);
    r = solve_steady(m, in);
    (r.loads.ct / m.solidity() < 0.10 ? lo : hi) = in.collective;
  }
  const double fm = std::pow(r.loads.ct, 1.5) / std::sqrt(2.0) / r.loads.cq;
  EXPECT_NEAR(r.loads.ct / m.solidity(), 0.10, 1e-4);
  std::printf("[fm] shipped rotor, BEMT + tip loss, CT/sigma = %.4f: collective %.3f deg, FM %.4f\n",
              r.loads.ct / m.solidity(), rad2deg(in.collective), fm);
  EXPECT_GE(fm, 0.65);
  EXPECT_LE(fm, 0.85);
}

// ---- Forward-flight flapping -------------------------------------------------------------------
// Reference 1 (textbook): classical first-harmonic flapping, central hinge, uniform inflow, untwisted,
// linear lift, no cyclic (Johnson, Helicopter Theory 1980, eqs. 5.41-5.43; Bramwell 2001 Ch. 3):
//   a0 = gamma/8 [theta (1 + mu^2) - 4/3 lambda],  a1 = 2 mu (4/3 theta - lambda)/(1 - mu^2/2),
//   b1 = (4/3) mu a0 / (1 + mu^2/2)        (lambda: inflow through the hub plane, the model's output).
// This closed form is the exact first-harmonic balance of the flap equation LINEARIZED in the flap
// angle (sin beta = beta, cos beta = 1). The rotor model keeps the exact flap geometry (element at
// radius r cos beta, in-plane velocity Omega r cos beta, normal velocity mu sin(beta) cos psi,
// centrifugal moment I Omega^2 sin(beta) cos(beta)). With a1 ~ 4-7 deg and a0 ~ 3 deg the products
// a0*a1 are of the same order as the mu*a0 term that drives b1: in the first-harmonic balance b1 is
// +0.7 % (mu 0.1), +3.5 % (mu 0.2), +8.8 % (mu 0.3) above the linear form, while a0, a1 change by < 0.5 %.
// The full periodic response (individual blades) adds the higher flap harmonics, which the one-harmonic
// closed form also drops: +0.4 / +1.6 / +3.5 % more (the 3-12 % "discrepancy" reported before). The
// two largest terms are Omega r cos(beta) in ut (lowers b1) and the centrifugal sin(beta) cos(beta)
// (raises it). Reverse flow and stall clipping of the test airfoil change b1 by < 0.02 %.
//
// Reference 2 (exact): the periodic solution of the same rigid-blade flap equation WITHOUT the small-
// flap-angle linearization, written independently here in non-dimensional form (psi = Omega t, x = r/R):
//   beta'' + sin(beta) cos(beta) = (gamma/2) int_0^1 x [theta ut^2 - ut up] dx,
//   ut = x cos(beta) + mu sin(psi),  up = lambda cos(beta) + mu sin(beta) cos(psi) + x beta',
// (small inflow angle in the aerodynamics, as in the model's small_angle option) with the radial
// integral done in closed form, solved by Fourier-Galerkin harmonic balance with K harmonics (Newton).
// With exact_geometry = false and K = 1 it reproduces the textbook form (checked to 1e-9 below).
namespace {
struct FlapHarmonics {
  double a0 = 0.0, a1 = 0.0, b1 = 0.0;
};
FlapHarmonics flap_reference(double gamma, double theta, double mu, double lambda, int K, bool exact_geometry) {
  const int n = 2 * K + 1;  // unknowns [b0, b1c, b1s, b2c, b2s, ...]
  const int npsi = 256;     // azimuth quadrature of the Galerkin projection (spectrally accurate)
  auto residual = [&](const Eigen::VectorXd& c) {
    Eigen::VectorXd r = Eigen::VectorXd::Zero(n);
    for (int j = 0; j < npsi; ++j) {
      const double psi = 2.0 * kPi * j / npsi, sp = std::sin(psi), cp = std::cos(psi);
      double b = c(0), bd = 0.0, bdd = 0.0;
      for (int h = 1; h <= K; ++h) {
        const double ch = std::cos(h * psi), sh = std::sin(h * psi), bc = c(2 * h - 1), bs = c(2 * h);
        b += bc * ch + bs * sh;
        bd += h * (-bc * sh + bs * ch);
        bdd += -h * h * (bc * ch + bs * sh);
      }
      const double C = exact_geometry ? std::cos(b) : 1.0, S = exact_geometry ? std::sin(b) : b;
      const double A = lambda * C + mu * S * cp;  // up = A + x beta'
      // int_0^1 x ut^2 dx and int_0^1 x ut up dx for ut = x C + mu sin(psi), up = A + x beta'.
      const double i_ut2 = C * C / 4.0 + 2.0 * C * mu * sp / 3.0 + mu * mu * sp * sp / 2.0;
      const double i_utup = C * bd / 4.0 + (C * A + mu * sp * bd) / 3.0 + mu * sp * A / 2.0;
      const double res = bdd + S * C - 0.5 * gamma * (theta * i_ut2 - i_utup);
      r(0) += res / npsi;
      for (int h = 1; h <= K; ++h) {
        r(2 * h - 1) += 2.0 * res * std::cos(h * psi) / npsi;
        r(2 * h) += 2.0 * res * std::sin(h * psi) / npsi;
      }
    }
    return r;
  };
  Eigen::VectorXd c = Eigen::VectorXd::Zero(n);
  for (int it = 0; it < 30; ++it) {
    const Eigen::VectorXd r = residual(c);
    if (r.cwiseAbs().maxCoeff() < 1e-15) break;
    Eigen::MatrixXd J(n, n);
    constexpr double kStep = 1e-7;
    for (int k = 0; k < n; ++k) {
      Eigen::VectorXd cp = c;
      cp(k) += kStep;
      J.col(k) = (residual(cp) - r) / kStep;
    }
    c -= J.fullPivLu().solve(r);
  }
  return {c(0), -c(1), -c(2)};  // beta = a0 - a1 cos psi - b1 sin psi
}
}  // namespace

// The reference solver itself: linearized, one harmonic = the textbook closed form (to 1e-9 rad).
TEST(RotorPhysics, FlapReferenceReproducesTextbookWhenLinearized) {
  const double gamma = 5.0, th = deg2rad(8.0);
  for (double mu : {0.1, 0.2, 0.3, 0.4}) {
    const double lam = 0.01;
    const auto r = flap_reference(gamma, th, mu, lam, 1, false);
    const double a0 = gamma / 8.0 * (th * (1.0 + mu * mu) - 4.0 / 3.0 * lam);
    EXPECT_NEAR(r.a0, a0, 1e-9) << mu;
    EXPECT_NEAR(r.a1, 2.0 * mu * (4.0 / 3.0 * th - lam) / (1.0 - 0.5 * mu * mu), 1e-9) << mu;
    EXPECT_NEAR(r.b1, 4.0 / 3.0 * mu * a0 / (1.0 + 0.5 * mu * mu), 1e-9) << mu;
  }
}

// Model vs. the exact periodic reference: a0, a1, b1 within 2 % at mu = 0.1, 0.2, 0.3, for
// both load forms (revolution average: first-harmonic balance, reference K = 1; individual blades: full
// periodic response, reference K = 6). Also: a0, a1 within 2 % of the textbook form at every mu, and b1
// within 2 % of the textbook form at small mu (0.1), where the flap angles are small.
TEST(RotorPhysics, FlappingForwardFlight) {
  RotorParams p = simple_rotor(0.0, 10.0, 0.0);
  for (LoadForm form : {LoadForm::revolution_average, LoadForm::individual_blades}) {
    p.options.load_form = form;
    const RotorModel m(p);
    const double gamma = 1.225 * 5.73 * 0.3 * std::pow(5.0, 4) / m.inertia().i_beta;
    const int K = form == LoadForm::revolution_average ? 1 : 6;
    for (double mu : {0.1, 0.2, 0.3}) {
      auto in = hover_input(deg2rad(8.0), 40.0);
      const double V = mu * 40.0 * 5.0 / std::cos(deg2rad(-4.0));
      in.v_air_s = Vec3(V * std::cos(deg2rad(-4.0)), V * std::sin(deg2rad(-4.0)), 0.0);  // disk tilted back 4 deg
      const auto r = solve_steady(m, in);
      const double th = in.collective, lam = r.loads.lambda;
      const auto ref = flap_reference(gamma, th, mu, lam, K, true);
      const std::string tag = std::string(to_string(form)) + " mu " + std::to_string(mu);
      EXPECT_NEAR(r.loads.a0, ref.a0, 0.02 * std::abs(ref.a0)) << tag;
      EXPECT_NEAR(r.loads.a1, ref.a1, 0.02 * std::abs(ref.a1)) << tag;
      EXPECT_NEAR(r.loads.b1, ref.b1, 0.02 * std::abs(ref.b1)) << tag;
      const double a0 = gamma / 8.0 * (th * (1.0 + mu * mu) - 4.0 / 3.0 * lam);
      const double a1 = 2.0 * mu * (4.0 / 3.0 * th - lam) / (1.0 - 0.5 * mu * mu);
      const double b1 = 4.0 / 3.0 * mu * a0 / (1.0 + 0.5 * mu * mu);
      EXPECT_NEAR(r.loads.a0, a0, 0.02 * std::abs(a0)) << tag;
      EXPECT_NEAR(r.loads.a1, a1, 0.02 * std::abs(a1)) << tag;
      if (mu < 0.15) {
        EXPECT_NEAR(r.loads.b1, b1, 0.02 * std::abs(b1)) << tag;
      }
      // Diagnostics for README.md: linearized geometry with the same harmonics isolates the part of
      // the textbook difference due to higher flap harmonics (individual blades only).
      const auto lin = flap_reference(gamma, th, mu, lam, K, false);
      std::printf("[flap] %-18s mu %.1f  b1 model %.6f  exact %.6f (%+.3f %%)  textbook %.6f (%+.2f %%)  "
                  "linearized-K%d %.6f\n",
                  to_string(form), mu, r.loads.b1, ref.b1, 100.0 * (r.loads.b1 / ref.b1 - 1.0), b1,
                  100.0 * (r.loads.b1 / b1 - 1.0), K, lin.b1);
    }
  }
}

// Reference: rigid blade on an offset hinge, uniform mass: nu_beta^2 = 1 + (3/2) e/(1 - e)
// (paper 000 after eq. 3; Johnson 2013 Ch. 5). Checked (a) from the computed mass integrals to 1e-9 and
// (b) from the free flapping frequency in vacuum (time-domain integration, zero crossings) to 0.2 %.
TEST(RotorPhysics, FlapFrequencyWithHingeOffset) {
  for (double ebar : {0.0, 0.05, 0.1}) {
    RotorParams p = simple_rotor(ebar * 5.0, 8.0, 0.0);
    p.options.load_form = LoadForm::individual_blades;
    const RotorModel m(p);
    const double nu2 = 1.0 + 1.5 * ebar / (1.0 - ebar);
    EXPECT_NEAR(m.flap_nu2(40.0), nu2, 1e-9);
    RotorInput in = hover_input(0.0, 40.0);
    in.density = 0.0;  // vacuum: no aerodynamic moment
    RotorState x;
    x.beta[0] = 0.01;
    const double W = 40.0, dt = 2.0 * kPi / W / 400.0;
    double t = 0.0, prev = x.beta[0];
    std::vector<double> crossings;
    for (int i = 0; i < 400 * 6; ++i) {  // RK4, six revolutions
      auto deriv = [&](const RotorState& s, RotorState& d) {
        RotorLoads L;
        in.azimuth = W * t;
        m.evaluate(s, in, d, L);
      };
      RotorState k1, k2, k3, k4, xt = x;
      deriv(x, k1);
      for (int b = 0; b < 3; ++b) { xt.beta[b] = x.beta[b] + 0.5 * dt * k1.beta[b]; xt.beta_dot[b] = x.beta_dot[b] + 0.5 * dt * k1.beta_dot[b]; }
      deriv(xt, k2);
      for (int b = 0; b < 3; ++b) { xt.beta[b] = x.beta[b] + 0.5 * dt * k2.beta[b]; xt.beta_dot[b] = x.beta_dot[b] + 0.5 * dt * k2.beta_dot[b]; }
      deriv(xt, k3);
      for (int b = 0; b < 3; ++b) { xt.beta[b] = x.beta[b] + dt * k3.beta[b]; xt.beta_dot[b] = x.beta_dot[b] + dt * k3.beta_dot[b]; }
      deriv(xt, k4);
      for (int b = 0; b < 3; ++b) {
        x.beta[b] += dt / 6 * (k1.beta[b] + 2 * k2.beta[b] + 2 * k3.beta[b] + k4.beta[b]);
        x.beta_dot[b] += dt / 6 * (k1.beta_dot[b] + 2 * k2.beta_dot[b] + 2 * k3.beta_dot[b] + k4.beta_dot[b]);
      }
      t += dt;
      if (prev > 0.0 && x.beta[0] <= 0.0) crossings.push_back(t - dt * x.beta[0] / (x.beta[0] - prev));
      prev = x.beta[0];
    }
    ASSERT_GE(crossings.size(), 3u);
    const double period = (crossings.back() - crossings.front()) / (crossings.size() - 1);
    const double nu = 2.0 * kPi / period / W;
    EXPECT_NEAR(nu / std::sqrt(nu2), 1.0, 2e-3) << "ebar " << ebar;
  }
}

// Reference: the two load forms discretize the same blade model; in steady flight the revolution mean
// of the instantaneous individual-blade loads equals the per-revolution average to <= 0.5 %.
// Shipped rotor (NACA 23012 table, exact elements), forward flight mu ~ 0.15 and hover.
TEST(RotorPhysics, IndividualBladesMatchRevolutionAverage) {
  const RotorModel ship = RotorModel::load(kData + "rotors/paper000_rotor.yaml");
  for (double V : {0.0, 30.0}) {
    RotorInput in = hover_input(deg2rad(10.0), ship.params().omega_nominal);
    in.specific_force_s = Vec3(0, kStandardGravity, 0);
    in.v_air_s = Vec3(V * std::cos(deg2rad(5.0)), V * std::sin(deg2rad(5.0)), 0.0);
    RotorOptions o = ship.params().options;
    o.load_form = LoadForm::individual_blades;
    const auto ri = solve_steady(ship.with_options(o), in);
    o.load_form = LoadForm::revolution_average;
    o.n_azimuth = 72;
    const auto ra = solve_steady(ship.with_options(o), in);
    EXPECT_NEAR(ri.loads.thrust / ra.loads.thrust, 1.0, 5e-3) << V;
    EXPECT_NEAR(ri.loads.torque / ra.loads.torque, 1.0, 5e-3) << V;
  }
}

// Reference: eq. 12 itself. lambda - mu tan(alpha) - CT/(2 sqrt(mu^2 + lambda^2)) = 0 to 1e-10 for
// V/(Omega R) 0..0.5 (mu = V cos alpha, lambda_c = V sin alpha, eq. 10) and alpha -90..90 deg,
// including hover, vertical climb, vortex ring and windmill-brake states.
TEST(RotorPhysics, GlauertInflowResidual) {
  for (double ct : {-0.004, 0.001, 0.006, 0.012, 0.02}) {
    for (int iv = 0; iv <= 20; ++iv) {
      const double vbar = 0.5 * iv / 20.0;
      for (int ia = -90; ia <= 90; ia += 5) {
        const double al = deg2rad(ia);
        const double mu = vbar * std::cos(al), lc = vbar * std::sin(al);
        const double li = solve_glauert_inflow(ct, std::abs(mu) < 1e-15 ? 0.0 : mu, lc);
        const double lam = lc + li;
        const double res = li * 2.0 * std::hypot(mu, lam) - ct;  // eq. 12 multiplied by 2 sqrt(mu^2+lambda^2)
        ASSERT_LE(std::abs(res), 1e-10) << "ct " << ct << " V " << vbar << " alpha " << ia;
        if (std::hypot(mu, lam) > 1e-6) {
          ASSERT_LE(std::abs(lam - lc - ct / (2.0 * std::hypot(mu, lam))), 1e-10);
        }
      }
    }
  }
}

// Reference: mirror symmetry. Reversing the sense of rotation is a reflection z -> -z of the shaft
// frame; with the flight condition mirrored (V_z -> -V_z, (w_x, w_y) -> -(w_x, w_y)), F_z, M_x and M_y
// change sign and F_x, F_y, M_z are unchanged (to round-off, 1e-9 relative).
TEST(RotorPhysics, SenseOfRotationMirrorSymmetry) {
  const RotorModel ship = RotorModel::load(kData + "rotors/paper000_rotor.yaml");
  for (InflowModel im : {InflowModel::uniform, InflowModel::drees, InflowModel::pitt_peters}) {
    RotorOptions o = ship.params().options;
    o.inflow = im;
    o.load_form = LoadForm::revolution_average;
    const RotorModel a = ship.with_options(o), b = a.with_sense(-1);
    RotorInput in = hover_input(deg2rad(9.0), ship.params().omega_nominal);
    in.specific_force_s = Vec3(0.3, kStandardGravity, 0.2);
    in.v_air_s = Vec3(35.0, 2.0, 6.0);
    in.omega_s = Vec3(0.1, 0.05, 0.2);
    in.cyclic_cos = deg2rad(1.0);
    in.cyclic_sin = deg2rad(-2.0);
    const auto ra = solve_steady(a, in);
    RotorInput im_ = in;
    im_.v_air_s.z() = -in.v_air_s.z();
    im_.specific_force_s.z() = -in.specific_force_s.z();
    im_.omega_s = Vec3(-in.omega_s.x(), -in.omega_s.y(), in.omega_s.z());
    const auto rb = solve_steady(b, im_);
    const Vec3 F = ra.loads.force_s, M = ra.loads.moment_s, Fb = rb.loads.force_s, Mb = rb.loads.moment_s;
    const double fs = F.norm(), ms = M.norm();
    EXPECT_NEAR(Fb.x(), F.x(), 1e-9 * fs);
    EXPECT_NEAR(Fb.y(), F.y(), 1e-9 * fs);
    EXPECT_NEAR(Fb.z(), -F.z(), 1e-9 * fs);
    EXPECT_NEAR(Mb.x(), -M.x(), 1e-9 * ms);
    EXPECT_NEAR(Mb.y(), -M.y(), 1e-9 * ms);
    EXPECT_NEAR(Mb.z(), M.z(), 1e-9 * ms);
    EXPECT_GT(std::abs(F.z()), 1.0);  // the side force is not trivially zero
  }
}
