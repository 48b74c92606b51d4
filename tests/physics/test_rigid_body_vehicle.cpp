// The generic rigid-body vehicle and the run loop against analytic solutions.
#include <gtest/gtest.h>

#include <cstring>
#include <thread>

#include "../support/test_util.hpp"
#include "fdyn/sim/scenario.hpp"
#include "fdyn/models/rigid_body/rigid_body_vehicle.hpp"
#include "fdyn/models/registry.hpp"

using namespace fdyn;

// Point mass with quadratic drag falling in constant-density air:
// V(t) = V_t tanh(g t / V_t), V_t = sqrt(2 m g / (rho c S)) (e.g. Anderson, Introduction to Flight).
TEST(RigidBodyVehicle, QuadraticDragReachesAnalyticTerminalSpeed) {
  test::TempDir d;
  d.write("ball.yaml",
          "type: rigid_body\nmass_properties: {mass: 5, inertia: {Ixx: 0.02, Iyy: 0.02, Izz: 0.02}}\n"
          "reference: {area: 0.0314159265, span: 0.2, chord: 0.2}\naerodynamics: {axes: wind, c_xa: 0.47}\n");
  const auto sc = d.write("drop.yaml",
                          "vehicle: ball.yaml\nduration: 20\noutput_rate: 10\nintegrator: {method: rk4, step: 0.005}\n"
                          "environment: {atmosphere: {model: constant, density: 1.225}, gravity: constant}\n"
                          "initial: {position_g: [0, 5000, 0]}\n");
  const Scenario s = load_scenario(sc);
  const RunResult r = simulate(*s.vehicle, s.environment, s.x0, s.u0, s.controllers, s.run);
  const double g = 9.80665, Vt = std::sqrt(2 * 5 * g / (1.225 * 0.47 * 0.0314159265));
  const auto t = r.history.column("t"), V = r.history.column("V");
  ASSERT_EQ(t.size(), 201u);
  for (std::size_t i = 0; i < t.size(); i += 20) EXPECT_NEAR(V[i], Vt * std::tanh(g * t[i] / Vt), 1e-6 * Vt) << t[i];
  EXPECT_NEAR(t.back(), 20.0, 1e-12);
  EXPECT_NEAR(r.history.column("alpha").back(), 90.0, 1e-9);  // falling vertically: flow from below
}

// Wind: a body at rest in the air mass drifts with the wind and feels no drag.
TEST(RigidBodyVehicle, DriftsWithConstantWind) {
  test::TempDir d;
  d.write("ball.yaml",
          "type: rigid_body\nmass_properties: {mass: 5, inertia: {Ixx: 0.02, Iyy: 0.02, Izz: 0.02}}\n"
          "reference: {area: 0.03, span: 0.2, chord: 0.2}\naerodynamics: {axes: wind, c_xa: 0.5}\n");
  const auto sc = d.write("w.yaml",
                          "vehicle: ball.yaml\nduration: 5\nintegrator: {method: dopri5, rtol: 1e-10}\n"
                          "environment: {gravity: none, wind_g: [3, 0, -4]}\n"
                          "initial: {position_g: [0, 100, 0], velocity_g: [3, 0, -4]}\n");
  const Scenario s = load_scenario(sc);
  const RunResult r = simulate(*s.vehicle, s.environment, s.x0, s.u0, s.controllers, s.run);
  EXPECT_NEAR(r.history.column("x_g").back(), 15.0, 1e-9);
  EXPECT_NEAR(r.history.column("z_g").back(), -20.0, 1e-9);
  EXPECT_NEAR(r.history.column("V").back(), 0.0, 1e-9);
}

// Same input, same build => bit-identical history (serial and in parallel threads).
TEST(RigidBodyVehicle, RunsAreDeterministicAcrossThreads) {
  const Scenario s = load_scenario(test::source_path("data/scenarios/sphere_drop.yaml"));
  const RunResult a = simulate(*s.vehicle, s.environment, s.x0, s.u0, s.controllers, s.run);
  std::vector<RunResult> b(2);
  std::vector<std::thread> th;
  for (auto& rr : b) th.emplace_back([&] { rr = simulate(*s.vehicle, s.environment, s.x0, s.u0, s.controllers, s.run); });
  for (auto& t : th) t.join();
  for (const auto& rr : b) {
    ASSERT_EQ(rr.history.data.size(), a.history.data.size());
    EXPECT_EQ(0, std::memcmp(rr.history.data.data(), a.history.data.data(), a.history.data.size() * sizeof(double)));
  }
}

// A vehicle whose dynamics blow up: the run stops with time and variable named.
namespace {
class Exploding final : public Vehicle {
 public:
  std::string type() const override { return "test"; }
  std::string name() const override { return "exploding"; }
  const std::vector<Signal>& states() const override { return s_; }
  const std::vector<Signal>& inputs() const override { return in_; }
  const std::vector<Signal>& outputs() const override { return s_; }
  Vec initial_state(const InitialCondition&, const Environment&) const override { return Vec::Ones(2); }
  Vec default_input() const override { return Vec(0); }
  void derivatives(double, const Vec& x, const Vec&, const Environment&, Vec& d) const override {
    d[0] = 0;
    d[1] = x[1] * x[1];  // y' = y^2, y(0) = 1: blows up at t = 1
  }
  void output(double, const Vec& x, const Vec&, const Environment&, Vec& y) const override { y = x; }
  std::vector<Signal> s_ = {{"calm", "1"}, {"wild", "1"}}, in_;
};
}  // namespace

TEST(Runner, DivergenceStopsWithTimeAndVariable) {
  Exploding v;
  RunSettings rs;
  rs.duration = 2.0;
  rs.integrator.step = 0.01;
  try {
    simulate(v, Environment{}, Vec::Ones(2), Vec(0), {}, rs);
    FAIL() << "divergence not detected";
  } catch (const NumericalError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'wild'"), std::string::npos) << m;
    EXPECT_NE(m.find("t = "), std::string::npos) << m;
  }
}
