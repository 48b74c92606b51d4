// Physics tests of the high-angle-of-attack model (paper 001) with the Su-27-class data set.
// References: the facts stated in paper 001 (trim B, equilibrium C, settling by ~40 s, Cobra,
// unstable B / stable C) and independent mathematical truths (the explicit alpha-dot solves the
// implicit eq. 12; Hurwitz <-> eigenvalues; closed-form indicators <-> the matrix's cubic; a
// linearization converges when the step halves; the linear solution is the small-perturbation
// limit of the nonlinear one). Tolerances are stated per test.
#include "fdyn/build_info.hpp"
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "fdyn/analysis/modes.hpp"
#include "fdyn/models/high_alpha/high_alpha_study.hpp"

namespace fdyn {
namespace {

using HA = HighAlphaLongitudinal;
namespace ha = high_alpha;

struct Fixture {
  std::shared_ptr<const HA> veh;
  Environment env;
  ha::Equilibrium B, C;
  IntegratorSettings is;
};

const Fixture& fx() {
  static const Fixture f = [] {
    Fixture f;
    f.veh = load_high_alpha_file(std::filesystem::path(FDYN_SOURCE_DIR) / "data/vehicles/su27_high_alpha.yaml");
    f.env = ha::paper_environment(5000.0);
    f.B = ha::trim_level_flight(*f.veh, f.env, 138.0, 5000.0, deg2rad(5.0), 0.0, 2.0e4);
    f.C = ha::trim_equilibrium(*f.veh, f.env, f.B.u[HA::kPhi], f.B.u[HA::kThrust], 5000.0, 69.0, deg2rad(40.0),
                               deg2rad(15.0));
    f.is.method = IntegratorSettings::Method::dopri5;
    f.is.rtol = 1e-9;
    f.is.atol = 1e-9;
    f.is.max_step = 0.05;
    return f;
  }();
  return f;
}

Vec hold(const Vec& u) { return u; }

// Paper: V = 138 m/s, H = 5000 m, alpha = theta = 6.28 deg, phi = 0.69 deg, x = 0.96.
TEST(HighAlphaPhysics, TrimAtBReproducesThePaper) {
  const auto& f = fx();
  ASSERT_TRUE(f.B.trim.converged) << f.B.trim.message;
  EXPECT_LE(f.B.trim.residual_norm, 1e-9);
  Vec xd(HA::kStateCount);
  f.veh->derivatives(0, f.B.x, f.B.u, f.env, xd);
  for (int i : ha::paper_states()) EXPECT_LE(std::abs(xd[i]), 1e-9) << f.veh->states()[i].name;
  EXPECT_NEAR(rad2deg(f.B.x[HA::kAlpha]), 6.28, 1e-6);
  EXPECT_NEAR(rad2deg(f.B.u[HA::kPhi]), 0.69, 1e-6);
  EXPECT_NEAR(f.B.x[HA::kXsep], 0.96, 1e-6);
  // Statically unstable: dmz/dalpha > 0 at B.
  double cx, cy, m1, m2;
  const double h = 1e-4;
  f.veh->static_coefficients(f.B.x[HA::kAlpha] + h, f.B.u[HA::kPhi], cx, cy, m1);
  f.veh->static_coefficients(f.B.x[HA::kAlpha] - h, f.B.u[HA::kPhi], cx, cy, m2);
  EXPECT_GT(m1 - m2, 0.0);
}

TEST(HighAlphaPhysics, EigenvaluesUnstableAtBStableAtC) {
  const auto& f = fx();
  const auto eB = sorted_eigenvalues(ha::linearize_paper(*f.veh, f.env, f.B.x, f.B.u).A);
  EXPECT_GT(eB[0].real(), 0.05) << "B must have a positive real part";
  // C: paper V ~ 69 m/s, alpha ~ 41.5 deg, theta ~ 16.61 deg, x ~ 0.689.
  ASSERT_TRUE(f.C.trim.converged) << f.C.trim.message;
  EXPECT_NEAR(f.C.x[HA::kV], 69.0, 0.05);
  EXPECT_NEAR(rad2deg(f.C.x[HA::kAlpha]), 41.5, 0.01);
  EXPECT_NEAR(rad2deg(f.C.x[HA::kTheta]), 16.61, 0.01);
  EXPECT_NEAR(f.C.x[HA::kXsep], 0.689, 1e-4);
  const Mat A = ha::linearize_paper(*f.veh, f.env, f.C.x, f.C.u).A;
  const auto m = modes(A, {{"V", ""}, {"alpha", ""}, {"omega_z", ""}, {"theta", ""}, {"x_sep", ""}, {"H", ""}},
                       {100, 1, 1, 1, 1, 1000});
  for (const auto& md : m) {
    if (md.eigenvalue.real() <= 0.0) continue;
    // Only the neutral height mode may be non-negative: real, tiny, dominated by H.
    EXPECT_FALSE(md.oscillatory);
    EXPECT_LT(md.eigenvalue.real(), 1e-6);
    ASSERT_FALSE(md.dominant.empty());
    EXPECT_EQ(md.dominant[0].first, "H");
  }
}

// Halving the step of the step rule changes the eigenvalues by <= 0.1 % (of |lambda|, or of the
// largest |lambda| for the near-zero H mode).
TEST(HighAlphaPhysics, JacobianStepRuleConverges) {
  const auto& f = fx();
  for (const auto* e : {&f.B, &f.C}) {
    const auto e1 = sorted_eigenvalues(ha::linearize_paper(*f.veh, f.env, e->x, e->u, kCbrtEpsilon).A);
    const auto e2 = sorted_eigenvalues(ha::linearize_paper(*f.veh, f.env, e->x, e->u, 0.5 * kCbrtEpsilon).A);
    const double big = e1.cwiseAbs().maxCoeff();
    for (Eigen::Index i = 0; i < e1.size(); ++i)
      EXPECT_LE(std::abs(e1[i] - e2[i]), 1e-3 * std::max(std::abs(e1[i]), 1e-3 * big)) << i;
  }
}

// Independent check of the explicit alpha-dot (eq. 23): the computed F must satisfy the implicit
// eq. (12)/(2), Thetadot = (P sin a + Y cos a - X sin a - m g cos Theta)/(m V), with X, Y
// containing F through the alpha-dot derivatives; and Vdot must equal eq. (1).
TEST(HighAlphaPhysics, ExplicitAlphaDotSolvesImplicitEquation) {
  const auto& f = fx();
  Vec x = f.B.x;
  x[HA::kAlpha] = deg2rad(35.0);
  x[HA::kOmegaZ] = deg2rad(20.0);
  x[HA::kXsep] = 0.9;
  x[HA::kV] = 90.0;
  const Vec u = f.B.u;
  const HighAlphaTerms r = f.veh->evaluate(x, u, f.env);
  const auto& p = f.veh->params();
  const double a = x[HA::kAlpha], Th = x[HA::kTheta] - a, V = x[HA::kV];
  const double thetadot = (u[1] * std::sin(a) + r.Y * std::cos(a) - r.X * std::sin(a) - p.mass * r.g * std::cos(Th)) /
                          (p.mass * V);
  EXPECT_NEAR(x[HA::kOmegaZ] - r.alpha_dot, thetadot, 1e-12);
  const double vdot = u[1] / p.mass * std::cos(a) - (r.X * std::cos(a) + r.Y * std::sin(a)) / p.mass - r.g * std::sin(Th);
  EXPECT_NEAR(r.V_dot, vdot, 1e-12);
  // A thrust increment dP at trim: dVdot = dP cos(a)/m - sin(a)/m qS Cy*^ad (b_A/V) dF, where
  // dF = -dP sin(a) / (m V + qS (b_A/V) Cy*^ad cos a) follows from eq. (12) (Cx*^ad = 0 here).
  Vec u2 = f.B.u;
  const double dP = 1000.0;
  u2[1] += dP;
  Vec xd(HA::kStateCount);
  f.veh->derivatives(0, f.B.x, u2, f.env, xd);
  const double aB = f.B.x[HA::kAlpha], VB = f.B.x[HA::kV];
  const HighAlphaTerms rB = f.veh->evaluate(f.B.x, f.B.u, f.env);
  const double qSb = rB.q * p.wing_area * p.mac / VB;
  ASSERT_EQ(p.cx_alphadot, 0.0);
  const double dF = -dP * std::sin(aB) / (p.mass * VB + qSb * p.cy_alphadot * std::cos(aB));
  EXPECT_NEAR(xd[HA::kAlpha], dF, 1e-12);
  EXPECT_NEAR(xd[HA::kV], dP * std::cos(aB) / p.mass - std::sin(aB) / p.mass * qSb * p.cy_alphadot * dF, 1e-12);
}

// Paper: the alpha(0) = 6.5 deg and V(0) = 137 m/s runs leave B and settle "with unchanged angle of
// attack" by ~40 s. Check: alpha within 2.5 deg of alpha_C from 40 s on, x near x_C, and at 60 s the
// state near the equilibrium at the (descending) current height: V within 3 m/s, theta within 3 deg.
TEST(HighAlphaPhysics, PerturbedRunsLeaveBAndSettleAtC) {
  const auto& f = fx();
  for (int which = 0; which < 2; ++which) {
    Vec x0 = f.B.x;
    if (which == 0) x0[HA::kAlpha] = deg2rad(6.5);
    else x0[HA::kV] = 137.0;
    const ha::Run r = ha::simulate(*f.veh, f.env, x0, hold(f.B.u), 60.0, 0.1, f.is);
    ASSERT_TRUE(r.stopped.empty()) << r.stopped;
    double amax = 0;
    for (std::size_t k = 0; k < r.t.size(); ++k) {
      amax = std::max(amax, r.x[k][HA::kAlpha]);
      if (r.t[k] >= 40.0 - 1e-9) {
        EXPECT_NEAR(rad2deg(r.x[k][HA::kAlpha]), 41.5, 2.5) << "run " << which << " t " << r.t[k];
        EXPECT_NEAR(r.x[k][HA::kXsep], 0.689, 0.05) << "run " << which << " t " << r.t[k];
      }
    }
    EXPECT_GT(rad2deg(amax), 45.0);  // it really left B
    const Vec& xe = r.x.back();
    const auto Ce = ha::trim_equilibrium(*f.veh, f.env, f.B.u[0], f.B.u[1], xe[HA::kH], 69, deg2rad(41), deg2rad(16));
    ASSERT_TRUE(Ce.trim.converged);
    EXPECT_NEAR(xe[HA::kV], Ce.x[HA::kV], 3.0);
    EXPECT_NEAR(rad2deg(xe[HA::kTheta]), rad2deg(Ce.x[HA::kTheta]), 3.0);
    EXPECT_NEAR(rad2deg(xe[HA::kAlpha]), rad2deg(Ce.x[HA::kAlpha]), 0.5);
  }
}

// Linear perturbed motion from C: for a small dtheta (0.1 deg) the linear solution along the
// reference (A(t) of eq. 34) matches the nonlinear difference within 2 % of the peak response over
// 20 s for V, alpha, omega_z, theta, x; the error grows with dtheta and exceeds 10 % at 30 deg.
TEST(HighAlphaPhysics, LinearResponseFromCMatchesAndThenDiverges) {
  const auto& f = fx();
  const double T = 20.0, dt = 0.05;
  const ha::Run ref = ha::simulate(*f.veh, f.env, f.C.x, hold(f.C.u), T, dt, f.is);
  const Mat A = ha::linearize_paper(*f.veh, f.env, f.C.x, f.C.u).A;
  std::vector<double> err;
  for (double d : {0.1, 1.0, 5.7, 15.0, 30.0}) {
    const auto c = ha::compare_linear(*f.veh, f.env, f.C, A, ref, deg2rad(d), T, dt, f.is);
    err.push_back(c.worst_along);
    std::cout << "dtheta " << d << " deg: linear (A along) vs nonlinear " << 100 * c.worst_along
              << " % of peak; constant A " << 100 * c.worst << " %\n";
  }
  EXPECT_LE(err[0], 0.02);
  EXPECT_GT(err[1], err[0]);
  EXPECT_GT(err[3], std::max(err[1], err[2]));
  EXPECT_GT(err[4], err[3]);
  EXPECT_GT(err[4], 0.1);
}

// Along the alpha(0) = 6.5 deg run: Hurwitz verdict of the cubic == eigenvalues of A3; the closed
// forms equal the cubic's coefficients to round-off (1e-9 relative); unstable at first (sigma_na > 0),
// stable at the end (Y_C < 1, sigma_na < 0, sigma_nk > 0) as in Fig. 16.
TEST(HighAlphaPhysics, ReducedModelIndicatorsAlongRun) {
  const auto& f = fx();
  Vec x0 = f.B.x;
  x0[HA::kAlpha] = deg2rad(6.5);
  const ha::Run r = ha::simulate(*f.veh, f.env, x0, hold(f.B.u), 60.0, 0.1, f.is);
  for (std::size_t k = 0; k < r.t.size(); ++k) {
    const auto m = reduced_order_model(*f.veh, r.x[k], r.u[k], f.env);
    const bool eig_stable = m.eigenvalues[0].real() < 0.0;
    EXPECT_EQ(m.hurwitz_stable, eig_stable) << r.t[k];
    EXPECT_EQ(m.indicators_stable, m.hurwitz_stable) << r.t[k];
    const double s2 = std::abs(m.a2) + 1.0 / f.veh->params().tau1;
    EXPECT_NEAR(m.a2, m.a2_closed, 1e-9 * s2);
    EXPECT_NEAR(m.a0, m.a0_closed, 1e-9 * (std::abs(m.a0) + std::abs(m.a1) + 1.0));
    EXPECT_NEAR(m.hurwitz_delta2, m.delta2_closed, 1e-9 * (std::abs(m.a1 * m.a2) + std::abs(m.a0) + 1.0));
  }
  const auto m0 = reduced_order_model(*f.veh, r.x.front(), r.u.front(), f.env);
  EXPECT_GT(m0.sigma_na, 0.0);
  const auto m1 = reduced_order_model(*f.veh, r.x.back(), r.u.back(), f.env);
  EXPECT_LT(m1.Y_C, 1.0);
  EXPECT_LT(m1.sigma_na, 0.0);
  EXPECT_GT(m1.sigma_nk, 0.0);
}

// The reduced model's short-period pair is within 10 % (|d lambda| / |lambda|) of the 6x6 pair at C.
TEST(HighAlphaPhysics, ReducedShortPeriodCloseToFullModelAtC) {
  const auto& f = fx();
  const auto m = reduced_order_model(*f.veh, f.C.x, f.C.u, f.env);
  std::complex<double> red(0, 0);
  for (int i = 0; i < 3; ++i)
    if (m.eigenvalues[i].imag() > 0) red = m.eigenvalues[i];
  ASSERT_GT(red.imag(), 0.0);
  const auto e6 = sorted_eigenvalues(ha::linearize_paper(*f.veh, f.env, f.C.x, f.C.u).A);
  double best = 1e9;
  for (Eigen::Index i = 0; i < e6.size(); ++i)
    if (e6[i].imag() > 0) best = std::min(best, std::abs(e6[i] - red) / std::abs(red));
  EXPECT_LE(best, 0.10);
  RecordProperty("short_period_rel_diff", std::to_string(best));
}

// The Cobra of the study file: alpha passes 90 deg, comes back below 20 deg, the run completes
// (flies on), x stays in [0, 1]; the speed loss and peak alpha are reported.
TEST(HighAlphaPhysics, CobraManoeuvre) {
  const auto& f = fx();
  const double p0 = f.B.u[0], P = f.B.u[1];
  const auto sched = ha::table_schedule({0, 0.5, 1.0, 2.5, 3.0, 4.5, 5.5, 7.0, 20},
                                        {p0, p0, p0 + deg2rad(-25), p0 + deg2rad(-25), p0 + deg2rad(10),
                                         p0 + deg2rad(10), p0 + deg2rad(-20), p0 + deg2rad(-3), p0 + deg2rad(-3)},
                                        std::vector<double>(9, P));
  const ha::Run r = ha::simulate(*f.veh, f.env, f.B.x, sched, 20.0, 0.05, f.is);
  ASSERT_TRUE(r.stopped.empty()) << r.stopped;
  EXPECT_NEAR(r.t.back(), 20.0, 1e-9);
  double amax = -1, tmax = 0, vmin = 1e9;
  for (std::size_t k = 0; k < r.t.size(); ++k) {
    if (r.x[k][HA::kAlpha] > amax) {
      amax = r.x[k][HA::kAlpha];
      tmax = r.t[k];
    }
    vmin = std::min(vmin, r.x[k][HA::kV]);
    EXPECT_GE(r.x[k][HA::kXsep], 0.0);
    EXPECT_LE(r.x[k][HA::kXsep], 1.0);
  }
  bool back = false;
  for (std::size_t k = 0; k < r.t.size(); ++k)
    if (r.t[k] > tmax && r.x[k][HA::kAlpha] < deg2rad(20.0)) back = true;
  EXPECT_GT(rad2deg(amax), 90.0);
  EXPECT_TRUE(back);
  RecordProperty("peak_alpha_deg", std::to_string(rad2deg(amax)));
  RecordProperty("speed_loss_m_s", std::to_string(138.0 - vmin));
  std::cout << "Cobra: peak alpha " << rad2deg(amax) << " deg at " << tmax << " s, speed loss " << 138.0 - vmin
            << " m/s\n";
}

// Balance curve at phi_B: zeros at B (unstable) and C (stable), as in Fig. 15.
TEST(HighAlphaPhysics, BalanceCurveHasBAndC) {
  const auto& f = fx();
  std::vector<ha::BalancePoint> z;
  ha::balance_curve(*f.veh, f.B.u[0], deg2rad(-10), deg2rad(120), deg2rad(0.25), z);
  ASSERT_EQ(z.size(), 2u);
  EXPECT_NEAR(rad2deg(z[0].alpha), 6.28, 1e-6);
  EXPECT_FALSE(z[0].statically_stable);
  EXPECT_NEAR(rad2deg(z[1].alpha), 41.5, 1e-6);
  EXPECT_TRUE(z[1].statically_stable);
}

}  // namespace
}  // namespace fdyn
