//! Robustness of the tiltrotor trim: helicopter-mode level flight at the
//! speeds that used to fail, the classical power bucket, and the trim map's classification (every
//! cell converged or a named limit, no bare solver failure).
#include <gtest/gtest.h>

#include <cmath>

#include "fdyn/models/tiltrotor/tiltrotor_trim.hpp"
#include "../support/tiltrotor_fixture.hpp"

namespace fdyn {
namespace {

const TiltrotorVehicle& averaged() { return test::tiltrotor_averaged(); }

TiltrotorTrimResult trim_at(double V, double delta_deg) {
  TiltrotorTrimSpec s;
  s.airspeed = V;
  s.delta = deg2rad(delta_deg);
  return trim_tiltrotor(averaged(), Environment{}, s);
}

// Regression: helicopter mode (delta = 90 deg) level flight at 48..52 m/s failed to converge
// (the wing strips next to the hub jumped out of the rotor wake when the wake skew passed them:
// a discontinuity of the loads, no root of the residual) and near 60 m/s. From the built-in
// guess, the trim must converge to the solver's tolerance: scaled residual <= 1e-8.
TEST(TrimRobust, HelicopterModeLevelFlightAt50And60Converges) {
  for (double V : {48.0, 50.0, 52.0, 60.0}) {
    const auto r = trim_at(V, 90.0);
    EXPECT_TRUE(r.converged) << V << " m/s: " << r.message;
    EXPECT_LE(r.residual, 1e-8) << V << " m/s";
    EXPECT_TRUE(r.within_limits) << V << " m/s: " << r.message;
    EXPECT_EQ(r.status, "ok") << V << " m/s";
  }
}

// Power required in helicopter mode vs speed: the classical "bucket" (momentum theory with
// parasite power; Leishman, Principles of Helicopter Aerodynamics, 2nd ed., ch. 5.3-5.4: the
// induced power falls from hover as v_i -> v_h^2 / V, the parasite power grows as V^3, the
// profile power stays nearly constant). Checked: the power falls monotonically from hover to a
// minimum and rises after it; the minimum lies between 1.4 v_h and 4 v_h (v_h = sqrt(T / (2 rho A))
// with T = W: rotor-only helicopters have their minimum near 1.5..2.5 v_h; here the wing unloads
// the rotor as speed grows, which moves it up: measured 50 m/s = 3.4 v_h); the minimum is 30..70 %
// of hover power (typical helicopters 40..60 %; measured 37 %, the wing carrying a third of the
// weight at 50 m/s).
TEST(TrimRobust, HelicopterPowerRequiredHasTheClassicalBucket) {
  const auto& v = averaged();
  const double W = v.params().mass * Environment{}.gravity.at(0.0);
  const double R = v.params().rotor[0]->params().radius;
  const double rho = Environment{}.atmosphere.at(0.0).density;
  const double v_h = std::sqrt(W / (2.0 * rho * 2.0 * kPi * R * R));  // two rotors
  std::vector<double> Vs, P;
  for (double V = 0.0; V <= 60.0 + 1e-9; V += 5.0) {
    const auto r = trim_at(V, 90.0);
    ASSERT_TRUE(r.within_limits) << V << " m/s: " << r.message;
    Vs.push_back(V);
    P.push_back(r.power_required);
  }
  const auto imin = static_cast<std::size_t>(std::min_element(P.begin(), P.end()) - P.begin());
  for (std::size_t i = 1; i <= imin; ++i) EXPECT_LT(P[i], P[i - 1]) << "falling to the minimum at " << Vs[i];
  for (std::size_t i = imin + 1; i < P.size(); ++i) EXPECT_GT(P[i], P[i - 1]) << "rising after the minimum at " << Vs[i];
  EXPECT_GT(Vs[imin], 1.4 * v_h);
  EXPECT_LT(Vs[imin], 4.0 * v_h);
  EXPECT_GT(P[imin], 0.3 * P[0]);
  EXPECT_LT(P[imin], 0.7 * P[0]);
  RecordProperty("v_min_power_m_s", std::to_string(Vs[imin]));
  RecordProperty("p_min_over_hover", std::to_string(P[imin] / P[0]));
}

// A trim prevented by a control limit names it and is confirmed with wider ranges: helicopter
// mode at 80 m/s needs more forward long cyclic than its 10 deg (the equilibrium exists with
// about 19 deg); the airplane mode at 20 m/s cannot carry the weight on the stalled wing.
TEST(TrimRobust, LimitsAreNamedNotSolverFailures) {
  const auto fast = trim_at(80.0, 90.0);
  EXPECT_FALSE(fast.converged);
  EXPECT_EQ(fast.status, "controls") << fast.message;
  EXPECT_TRUE(fast.limit_confirmed) << fast.message;
  EXPECT_NE(fast.message.find("long_cyclic"), std::string::npos) << fast.message;
  const auto slow = trim_at(20.0, 0.0);
  EXPECT_EQ(slow.status, "stall") << slow.message;
  EXPECT_NE(slow.message.find("wing stall"), std::string::npos) << slow.message;
}

}  // namespace
}  // namespace fdyn
