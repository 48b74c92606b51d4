//! Trim of the paper-000 tiltrotor (src/fdyn/vehicle/tiltrotor_trim.*): coordinated turn,
//! climb, individual-blade periodic trim, the scenario trim hook (`initial: {trim: ...}`).
#include <gtest/gtest.h>

#include <cmath>

#include "fdyn/sim/runner.hpp"
#include "fdyn/sim/scenario.hpp"
#include "fdyn/models/tiltrotor/tiltrotor_trim.hpp"
#include "../support/tiltrotor_fixture.hpp"
#include "../support/test_util.hpp"
#include "fdyn/models/registry.hpp"

namespace fdyn {
namespace {

const std::filesystem::path& kFile = test::kTiltrotorFile;
const TiltrotorVehicle& averaged() { return test::tiltrotor_averaged(); }

// Kinematics of a steady coordinated turn (any flight-mechanics text, e.g. Etkin & Reid 4.x):
// turn rate omega = g tan(phi) / V with phi the bank of the lift vector. The solver imposes
// omega = g tan(gamma_c)/V; the equilibrium it finds must have an Euler bank consistent with it
// (gamma ~ gamma_c within 2 % in tan, the rest being thrust/side-force tilt and the small alpha),
// body rates that are a pure rotation about the vertical (theta_dot = gamma_dot = 0,
// psi_dot = omega to 1e-9) and zero sideslip (1e-8).
TEST(TrimTurn, CoordinatedTurnSatisfiesTheKinematicTurnRate) {
  const auto& v = averaged();
  Environment env;
  TiltrotorTrimSpec s;
  s.delta = 0.0;
  s.airspeed = 70.0;
  s.turn_bank = deg2rad(30.0);
  const auto r = trim_tiltrotor(v, env, s);
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_LE(r.residual, 1e-8);
  const double g = env.gravity.at(0.0);
  EXPECT_NEAR(r.turn_rate, -g * std::tan(s.turn_bank) / s.airspeed, 1e-12);
  const RigidBodyState st = RigidBodyState::from(r.x.data());
  const EulerAngles e = st.euler();
  const Vec3 rates = euler_rates(e, st.omega_b);  // (theta_dot, psi_dot, gamma_dot)
  EXPECT_NEAR(rates(0), 0.0, 1e-9);
  EXPECT_NEAR(rates(2), 0.0, 1e-9);
  EXPECT_NEAR(rates(1), r.turn_rate, 1e-9);
  EXPECT_NEAR(aero_angles(st.v_b).beta, 0.0, 1e-8);
  EXPECT_NEAR(std::tan(e.gamma), std::tan(s.turn_bank), 0.02 * std::tan(s.turn_bank));
  // Load factor n = 1/cos(phi): the lift-like force (wing + tail + fuselage + rotors, along body
  // Y) balances n W within 3 %.
  const double n = 1.0 / std::cos(s.turn_bank);
  const double W = v.params().mass * g;
  EXPECT_NEAR(r.eval.force_b.y(), n * W * std::cos(e.theta), 0.03 * n * W);
  RecordProperty("turn_bank_deg", std::to_string(rad2deg(e.gamma)));
}

// Climb at the same airspeed costs about W * climb_rate more power (energy balance; the
// rotor's own efficiency in the climb changes it by a few %): tolerance 15 %.
TEST(TrimClimb, ClimbPowerIncrementIsWeightTimesClimbRate) {
  const auto& v = averaged();
  Environment env;
  TiltrotorTrimSpec s;
  s.delta = 0.0;
  s.airspeed = 80.0;
  const auto level = trim_tiltrotor(v, env, s);
  s.climb_rate = 4.0;
  const auto climb = trim_tiltrotor(v, env, s);
  ASSERT_TRUE(level.converged && climb.converged) << level.message << " / " << climb.message;
  const double dP = climb.power_required - level.power_required;
  const double W = v.params().mass * env.gravity.at(0.0);
  EXPECT_NEAR(dP, W * s.climb_rate, 0.15 * W * s.climb_rate);
}

// Power limit: at a speed beyond what 2 x installed power allows, the trim must be reported as
// not within limits with the power named (the CLI then exits with 3).
TEST(TrimLimits, ExcessPowerIsNamed) {
  const auto& v = averaged();
  Environment env;
  TiltrotorTrimSpec s;
  s.delta = 0.0;
  s.airspeed = 80.0;
  s.climb_rate = 30.0;
  const auto r = trim_tiltrotor(v, env, s);
  EXPECT_FALSE(r.within_limits);
  EXPECT_TRUE(r.power_exceeded) << r.message;
  EXPECT_NE(r.message.find("power required"), std::string::npos) << r.message;
}

// Individual-blade trim: settle to the periodic solution; the revolution-mean body accelerations
// must be small compared with g (the average form is the paper's own approximation of the
// individual-blade loads: 2 % of g, 0.02 rad/s^2) and the solution periodic (1e-4).
TEST(TrimPeriodic, IndividualBladeTrimIsPeriodic) {
  const TiltrotorVehicle v(read_tiltrotor_params(ConfigNode::load_file(kFile)));
  ASSERT_EQ(load_form_of(v), LoadForm::individual_blades);
  Environment env;
  TiltrotorTrimSpec s;
  const auto r = trim_tiltrotor(v, env, s);
  ASSERT_TRUE(r.within_limits) << r.message;
  EXPECT_LT(r.periodic_error, 1e-4);
  EXPECT_LT(r.mean_accel_b.norm(), 0.02 * 9.81);
  EXPECT_LT(r.mean_ang_accel_b.norm(), 0.02);
  RecordProperty("periodic_error", std::to_string(r.periodic_error));
  RecordProperty("mean_accel", std::to_string(r.mean_accel_b.norm()));
}

// A trim point fed to the runner from a scenario (`initial: {trim:}`) stays put for 10 s
// (drift bounded: 1 m, 1 deg; revolution-average rotors, RK4 10 ms).
TEST(TrimScenario, ScenarioTrimHookStartsFromTrimAndStaysPut) {
  test::TempDir d;
  const auto f = d.write("s.yaml", "vehicle: " + d.path().string() + "/v.yaml\nduration: 10\n"
                                   "integrator: {method: rk4, step: 0.01}\n"
                                   "initial: {position_g: [0, 100, 0], trim: {speed: 220 km/h, nacelle: 0}}\n");
  {
    std::string text;
    std::ifstream in(kFile);
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    const auto pos = text.find("load_form: individual_blades");
    ASSERT_NE(pos, std::string::npos);
    text.replace(pos, std::string("load_form: individual_blades").size(), "load_form: revolution_average");
    // The rotor file path is relative to the vehicle file: make it absolute.
    const auto rp = text.find("../rotors/");
    ASSERT_NE(rp, std::string::npos);
    const std::string data = std::filesystem::canonical(kFile.parent_path().parent_path()).string() + "/";
    text.replace(rp, 3, data);
    for (std::size_t p = text.find("../airfoils/"); p != std::string::npos; p = text.find("../airfoils/"))
      text.replace(p, 3, data);
    d.write("v.yaml", text);
  }
  const Scenario sc = load_scenario(f);
  const RigidBodyState s0 = RigidBodyState::from(sc.x0.data());
  EXPECT_NEAR(s0.v_b.norm(), 220 / 3.6, 1e-9);
  EXPECT_NEAR(s0.r_g.y(), 100.0, 1e-12);
  const RunResult r = simulate(*sc.vehicle, sc.environment, sc.x0, sc.u0, sc.controllers, sc.run);
  ASSERT_TRUE(r.stop_reason.empty()) << r.stop_reason;
  const RigidBodyState s1 = RigidBodyState::from(r.x_final.data());
  EXPECT_LT(std::abs(s1.r_g.y() - 100.0), 1.0);
  EXPECT_LT(std::abs(s1.v_b.norm() - s0.v_b.norm()), 0.5);
  EXPECT_LT(std::abs(rad2deg(s1.euler().theta - s0.euler().theta)), 1.0);
  EXPECT_LT(std::abs(rad2deg(s1.euler().gamma - s0.euler().gamma)), 1.0);
}

}  // namespace
}  // namespace fdyn
