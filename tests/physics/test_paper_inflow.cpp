//! The paper's inflow (rotor inflow `paper`, the shipped rotor's default): Glauert mean inflow
//! (eqs. 10-12), Drees gradients (eqs. 14-15) above mu ~ 0.15, Prandtl tip loss (eq. 16) in
//! axial flight as its effective induced factor 1/B, blended continuously; the shipped rotor
//! calibrated to the XV-15 hover test (Felker, Betzina & Signor, NASA TM-86833, 1985: figure of
//! merit about 0.75-0.80 at CT/sigma ~ 0.10, lower at light thrust).
#include "fdyn/build_info.hpp"
#include <gtest/gtest.h>

#include <cmath>

#include "fdyn/models/tiltrotor/tiltrotor_trim.hpp"
#include "fdyn/rotor/rotor.hpp"
#include "../support/tiltrotor_fixture.hpp"

namespace fdyn {
namespace {

const std::string kRotorFile = std::string(FDYN_SOURCE_DIR) + "/data/rotors/paper000_rotor.yaml";

TEST(PaperInflow, BlendIsContinuousAndSwitchesAroundMu015) {
  EXPECT_EQ(paper_inflow_blend(0.0), 0.0);
  EXPECT_EQ(paper_inflow_blend(0.10), 0.0);
  EXPECT_NEAR(paper_inflow_blend(0.15), 0.5, 1e-12);  // the paper's switch point
  EXPECT_EQ(paper_inflow_blend(0.20), 1.0);
  EXPECT_EQ(paper_inflow_blend(0.5), 1.0);
  double prev = 0.0;
  for (double mu = 0.0; mu <= 0.3; mu += 1e-4) {  // monotonic, steps bounded by the C1 slope 1.5/0.1
    const double w = paper_inflow_blend(mu);
    EXPECT_GE(w, prev - 1e-15);
    EXPECT_LE(w - prev, 15.0 * 1e-4 + 1e-12);
    prev = w;
  }
}

TEST(PaperInflow, TipLossFactorIsPrandtlsApproximation) {
  // B = 1 - sqrt(2 CT)/N (Leishman 2006 eq. 3.123 form); CT = 0.0115 (CT/sigma 0.1), N = 3: B = 0.9494.
  EXPECT_NEAR(tip_loss_induced_factor(0.0115, 3), 1.0 / (1.0 - std::sqrt(0.023) / 3.0), 1e-12);
  EXPECT_NEAR(tip_loss_induced_factor(0.0, 3), 1.0, 1e-15);
  EXPECT_NEAR(tip_loss_induced_factor(1.0, 3), 1.25, 1e-12);  // bounded, B >= 0.8
}

RotorModel shipped_average(InflowModel inflow) {
  const RotorModel ship = RotorModel::load(kRotorFile);
  RotorOptions o = ship.params().options;
  o.inflow = inflow;
  o.load_form = LoadForm::revolution_average;
  return ship.with_options(o);
}

//! Hover at CT/sigma = target by bisection on the collective; returns FM = CT^1.5 / (sqrt 2 CQ).
double hover_fm(const RotorModel& m, double ct_sigma, RotorLoads* out = nullptr) {
  RotorInput in;
  in.omega = m.params().omega_nominal;
  in.specific_force_s = Vec3(0, kStandardGravity, 0);
  double lo = 0.0, hi = deg2rad(25.0);
  RotorSteadyResult r;
  for (int i = 0; i < 40; ++i) {
    in.collective = 0.5 * (lo + hi);
    r = solve_steady(m, in);
    (r.loads.ct / m.solidity() < ct_sigma ? lo : hi) = in.collective;
  }
  if (out) *out = r.loads;
  return std::pow(r.loads.ct, 1.5) / std::sqrt(2.0) / r.loads.cq;
}

TEST(PaperInflow, ShippedRotorIsThePapersInflow) {
  const RotorModel ship = RotorModel::load(kRotorFile);
  EXPECT_EQ(ship.params().options.inflow, InflowModel::paper);
  EXPECT_TRUE(ship.params().options.tip_loss);
}

TEST(PaperInflow, ShippedRotorFigureOfMeritInsideTheXv15Band) {
  // Published XV-15 hover band (Felker et al., NASA TM-86833): FM 0.75-0.80 at CT/sigma ~ 0.10;
  // the test accepts 0.74-0.81 there and 0.66-0.82 over CT/sigma 0.07-0.13 (the measured curve
  // rises from ~0.7 at 0.07 to a flat maximum near 0.12).
  const RotorModel m = shipped_average(InflowModel::paper);
  for (double cts : {0.07, 0.10, 0.13}) {
    const double fm = hover_fm(m, cts);
    std::printf("[fm] shipped rotor, paper inflow, CT/sigma %.2f: FM %.4f\n", cts, fm);
    if (cts == 0.10) {
      EXPECT_GE(fm, 0.74);
      EXPECT_LE(fm, 0.81);
    } else {
      EXPECT_GE(fm, 0.66) << cts;
      EXPECT_LE(fm, 0.82) << cts;
    }
  }
}

TEST(PaperInflow, AxialFormMatchesBladeElementMomentumWithPrandtlTipLoss) {
  // The effective factor 1/B stands for eqs. 16-18 (BEMT with Prandtl's F per element): in hover
  // the torque of the two forms agrees within 2 % (measured 0.03-0.8 %) at CT/sigma 0.08-0.12 (same rotor; the file's
  // extra induced_factor, which BEMT does not use, set to 1 for the comparison).
  RotorParams p = shipped_average(InflowModel::paper).params();
  p.induced_factor = 1.0;
  const RotorModel mp(p), mb = shipped_average(InflowModel::bemt);
  for (double cts : {0.08, 0.12}) {
    RotorLoads lp, lb;
    hover_fm(mp, cts, &lp);
    hover_fm(mb, cts, &lb);
    std::printf("[bemt] CT/sigma %.2f: CQ paper form %.7f, BEMT + Prandtl %.7f\n", cts, lp.cq, lb.cq);
    EXPECT_NEAR(lp.cq, lb.cq, 0.02 * lb.cq) << cts;
  }
}

TEST(PaperInflow, NoJumpAcrossTheSwitch) {
  // Loads at mu just below and above the blend ends agree to 1e-6 (continuous model, no switch).
  const RotorModel m = shipped_average(InflowModel::paper);
  for (double mu_sw : {0.10, 0.15, 0.20}) {
    RotorLoads l[2];
    for (int k = 0; k < 2; ++k) {
      RotorInput in;
      in.omega = m.params().omega_nominal;
      in.collective = deg2rad(8.0);
      in.v_air_s = Vec3((mu_sw + (k ? 1e-7 : -1e-7)) * in.omega * m.params().radius, -2.0, 0.0);
      RotorState x = m.initial_state(in), xd;
      x.inflow[0] = 0.03;
      m.evaluate(x, in, xd, l[k]);
    }
    EXPECT_NEAR(l[0].thrust, l[1].thrust, 1e-6 * std::abs(l[0].thrust)) << mu_sw;
    EXPECT_NEAR(l[0].power, l[1].power, 1e-6 * std::abs(l[0].power)) << mu_sw;
  }
}

TEST(PaperInflow, HoverTrimPowerOfAnXv15ClassRotor) {
  // Ideal momentum power of the 2085 kg aircraft on two 5 m rotors at sea level:
  // 2 (W/2)^1.5 / sqrt(2 rho A) = 298 kW. A real rotor with download needs 1.25-1.45 times that.
  const TiltrotorVehicle& v = test::tiltrotor_averaged();
  TiltrotorTrimSpec s;
  s.delta = 0.5 * kPi;
  const TiltrotorTrimResult r = trim_tiltrotor(v, Environment{}, s);
  ASSERT_TRUE(r.converged) << r.message;
  const double T = 0.5 * v.params().mass * kStandardGravity, A = kPi * 2.5 * 2.5;
  const double p_ideal = 2.0 * std::pow(T, 1.5) / std::sqrt(2.0 * 1.225 * A);
  EXPECT_NEAR(p_ideal, 298e3, 1e3);
  std::printf("[hover] trim power %.1f kW = %.3f x ideal %.1f kW\n", r.power_required / 1e3,
              r.power_required / p_ideal, p_ideal / 1e3);
  EXPECT_GE(r.power_required / p_ideal, 1.25);
  EXPECT_LE(r.power_required / p_ideal, 1.45);
}

}  // namespace
}  // namespace fdyn
