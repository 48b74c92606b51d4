//! The five flight cases of paper 000 (data/scenarios/tiltrotor_case*.yaml) flown by the
//! tiltrotor autopilot: every scenario metric must pass its stated limit, and the limits
//! are re-checked from the time history independently of the controller's own diagnostics:
//!   case 1: height within +-10 m through the conversions;
//!   case 2: route legs within +-15 m cross-track (from the positions and the box geometry);
//!   case 3: bank within +-0.5 deg and height within +-3 m in the steady turns, turn rate within
//!           2 % of g tan(gamma)/V (heading rate from the unwrapped yaw angle; gamma, V measured);
//!   case 4: spirals: bank within +-0.5 deg, height within +-3 m of the climb/descent ramp;
//!   case 5: hover position within +-0.5 m of the initial point.
//! Runtime (one core, individual-blade rotors): about 35 s for all five.
#include "fdyn/build_info.hpp"
#include "fdyn/test_paths.hpp"
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <mutex>

#include "fdyn/sim/scenario.hpp"
#include "../support/test_util.hpp"
#include "fdyn/models/registry.hpp"

namespace fdyn {
namespace {

const std::filesystem::path kDir = std::filesystem::path(FDYN_SOURCE_DIR) / "data/scenarios";
constexpr double kG = 9.80665;  //!< [m/s^2] standard gravity (the scenarios' constant gravity)

struct CaseRun {
  History h;
  nlohmann::json metrics;
  std::string stop_reason;
};

const CaseRun& run_case(const std::string& file) {
  static std::map<std::string, CaseRun> cache;
  static std::mutex mu;
  std::lock_guard<std::mutex> lock(mu);
  auto it = cache.find(file);
  if (it != cache.end()) return it->second;
  const Scenario s = load_scenario(kDir / file);
  RunResult r = simulate(*s.vehicle, s.environment, s.x0, s.u0, s.controllers, s.run);
  CaseRun c;
  c.metrics = compute_metrics(s.metrics, r.history);
  c.stop_reason = r.stop_reason;
  c.h = std::move(r.history);
  return cache.emplace(file, std::move(c)).first->second;
}

void expect_all_metrics_pass(const CaseRun& c) {
  EXPECT_TRUE(c.stop_reason.empty()) << c.stop_reason;
  for (const auto& [name, m] : c.metrics.items())
    if (m.contains("pass")) {
      EXPECT_TRUE(m["pass"].get<bool>()) << name << " = " << m["value"];
    }
}

//! Max |col - ref| over rows with from <= t <= to.
double max_abs_dev(const History& h, const std::string& col, double ref, double from, double to) {
  const auto t = h.column("t"), v = h.column(col);
  double m = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= from && t[i] <= to) m = std::max(m, std::abs(v[i] - ref));
  return m;
}

double value_at(const History& h, const std::string& col, double time) {
  const auto t = h.column("t"), v = h.column(col);
  std::size_t i = 0;
  while (i + 1 < t.size() && t[i] < time) ++i;
  return v[i];
}

TEST(AutopilotCase5, HoverHoldsPositionThenClimbs) {
  const CaseRun& c = run_case("tiltrotor_case5_hover_climb.yaml");
  expect_all_metrics_pass(c);
  // Hover with position hold: within 0.5 m of the initial point (x_g, z_g) = (0, 0) [issue limit].
  const auto t = c.h.column("t"), x = c.h.column("x_g"), z = c.h.column("z_g"), y = c.h.column("y_g");
  double e = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] <= 30.0) e = std::max(e, std::hypot(x[i], z[i]));
  EXPECT_LT(e, 0.5);
  EXPECT_LT(max_abs_dev(c.h, "y_g", 30.0, 0.0, 30.0), 0.5);
  // Climb at 3 m/s from 30 s to 60 s: 90 m gained (within 3 m), forward speed ~ 8 m/s.
  EXPECT_NEAR(value_at(c.h, "y_g", 65.0) - 30.0, 90.0, 3.0);
  EXPECT_NEAR((value_at(c.h, "x_g", 60.0) - value_at(c.h, "x_g", 45.0)) / 15.0, 8.0, 0.5);
}

TEST(AutopilotCase3, SteadyLeftTurnsAtCommandedBank) {
  const CaseRun& c = run_case("tiltrotor_case3_turns.yaml");
  expect_all_metrics_pass(c);
  struct W { double bank_deg, from, to; };
  for (const W w : {W{-8.0, 25.0, 59.0}, W{-12.0, 75.0, 109.0}, W{-15.0, 125.0, 159.0}}) {
    SCOPED_TRACE("bank " + std::to_string(w.bank_deg));
    EXPECT_LT(max_abs_dev(c.h, "gamma", w.bank_deg, w.from, w.to), 0.5);   // issue: +-0.5 deg
    EXPECT_LT(max_abs_dev(c.h, "y_g", 100.0, w.from, w.to), 3.0);          // issue: +-3 m
    // Heading rate over the window from the unwrapped yaw angle vs g tan(gamma)/V (mean of the
    // measured bank and airspeed): within 2 % [issue].
    const auto t = c.h.column("t"), psi = c.h.column("psi"), gam = c.h.column("gamma"), V = c.h.column("V");
    double unwrapped = 0.0, prev = 0.0, p0 = 0.0, t0 = 0.0, t1 = 0.0, kin = 0.0;
    int n = 0;
    bool first = true;
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (t[i] < w.from || t[i] > w.to) continue;
      if (first) { unwrapped = psi[i]; p0 = psi[i]; t0 = t[i]; first = false; }
      else unwrapped += std::remainder(psi[i] - prev, 360.0);
      prev = psi[i];
      t1 = t[i];
      kin += kG * std::tan(deg2rad(-gam[i])) / V[i];
      ++n;
    }
    const double rate = deg2rad(unwrapped - p0) / (t1 - t0);
    kin /= n;
    EXPECT_NEAR(rate / kin, 1.0, 0.02);
    // ... and with the commanded bank (the bank error adds up to 0.5/8 = 6 %).
    EXPECT_NEAR(rate / (kG * std::tan(deg2rad(-w.bank_deg)) / (130.0 / 3.6)), 1.0, 0.06);
  }
}

TEST(AutopilotCase1, ConversionsHoldHeight) {
  const CaseRun& c = run_case("tiltrotor_case1_conversion.yaml");
  expect_all_metrics_pass(c);
  EXPECT_LT(max_abs_dev(c.h, "y_g", 100.0, 0.0, 280.0), 10.0);  // issue: +-10 m through the conversions
  // Conversion time ~ 90 s at 1 deg/s: delta below 1 deg from ~ 100 s, back above 89 deg by ~ 260 s.
  const auto t = c.h.column("t"), d = c.h.column("delta_nacelle");
  double t_air = -1, t_heli = -1;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t_air < 0 && d[i] < 1.0) t_air = t[i];
    if (t_air > 0 && t_heli < 0 && t[i] > 170.0 && d[i] > 89.0) t_heli = t[i];
  }
  EXPECT_NEAR(t_air - 10.0, 89.0, 3.0);
  EXPECT_NEAR(t_heli - 170.0, 89.0, 3.0);
  EXPECT_LT(max_abs_dev(c.h, "V", 220.0 / 3.6, 0.0, 280.0), 5.0);
}

TEST(AutopilotCase4, ClimbingAndDescendingSpirals) {
  const CaseRun& c = run_case("tiltrotor_case4_spirals.yaml");
  expect_all_metrics_pass(c);
  EXPECT_LT(max_abs_dev(c.h, "gamma", -10.0, 25.0, 99.0), 0.5);
  EXPECT_LT(max_abs_dev(c.h, "gamma", 10.0, 125.0, 199.0), 0.5);
  // Height follows the 3 m/s ramp: 200 + 3 (t - 10) while climbing.
  const auto t = c.h.column("t"), y = c.h.column("y_g");
  double e = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= 25.0 && t[i] <= 99.0) e = std::max(e, std::abs(y[i] - (200.0 + 3.0 * (t[i] - 10.0))));
  EXPECT_LT(e, 3.0);
}

TEST(AutopilotCase2, BoxRouteWithConversions) {
  const CaseRun& c = run_case("tiltrotor_case2_box.yaml");
  expect_all_metrics_pass(c);
  // Cross-track from the positions and the box geometry (north 8 km, west 5 km), on each leg
  // once 60 s have passed since the leg began (the turn onto it): within 15 m [issue].
  const auto t = c.h.column("t"), x = c.h.column("x_g"), z = c.h.column("z_g"), leg = c.h.column("leg");
  double leg_start = 0.0, prev_leg = -2.0, worst = 0.0;
  int checked = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (leg[i] != prev_leg) { leg_start = t[i]; prev_leg = leg[i]; }
    if (leg[i] < 0 || t[i] - leg_start < 60.0) continue;
    const int l = static_cast<int>(leg[i]);
    const double xt = l == 0 ? z[i] : l == 1 ? x[i] - 8000.0 : l == 2 ? z[i] + 5000.0 : x[i];
    worst = std::max(worst, std::abs(xt));
    ++checked;
  }
  EXPECT_GT(checked, 1000);
  EXPECT_LT(worst, 15.0);
  EXPECT_LT(max_abs_dev(c.h, "y_g", 100.0, 0.0, 450.0), 10.0);
}

TEST(AutopilotCases, FdynRunFliesCase5WithExitCode0) {
  test::TempDir d;
  const std::string cmd = std::string(FDYN_BINARY) + " run -q " + (kDir / "tiltrotor_case5_hover_climb.yaml").string() +
                          " --out " + (d.path() / "out").string();
  EXPECT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_TRUE(std::filesystem::exists(d.path() / "out/summary.json"));
  EXPECT_TRUE(std::filesystem::exists(d.path() / "out/history.csv"));
}

// Step convergence of the scenarios' integration policy (RK4 5 ms = 2 steps per 10 ms controller
// period, 15.7 steps per revolution at 80 rad/s): case 5 (hover, then climb) flown again at half the
// step. Reference: the half-step run (RK4's error falls 32x per halving, so it is the more exact
// one). Tolerance: every metric within 1e-3 of its value (absolute, in the metric's unit: m, m/s,
// deg, kW) plus 1e-4 relative — far inside the limits the metrics are judged by (0.5 m, 1 m/s).
// Measured: hover position 2.1e-4 m, climb speed 6.5e-5 m/s, peak power 5e-3 kW (8e-6 relative).
TEST(AutopilotCases, ScenarioStepPolicyIsConverged) {
  Scenario s = load_scenario(kDir / "tiltrotor_case5_hover_climb.yaml");
  ASSERT_NEAR(s.run.integrator.step, 0.005, 1e-12);
  const CaseRun& c = run_case("tiltrotor_case5_hover_climb.yaml");
  s.run.integrator.step *= 0.5;
  const RunResult fine = simulate(*s.vehicle, s.environment, s.x0, s.u0, s.controllers, s.run);
  ASSERT_TRUE(fine.stop_reason.empty()) << fine.stop_reason;
  const nlohmann::json mf = compute_metrics(s.metrics, fine.history);
  int compared = 0;
  for (const auto& [name, m] : c.metrics.items()) {
    const double a = m["value"].get<double>(), b = mf[name]["value"].get<double>();
    EXPECT_NEAR(a, b, 1e-3 + 1e-4 * std::abs(b)) << name;
    ++compared;
  }
  EXPECT_GE(compared, 5);
}

}  // namespace
}  // namespace fdyn
