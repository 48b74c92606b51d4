//! The model-kit interface: a vehicle type that exists only in this file (a point mass on a
//! line, with its own controller type) is added to a registry with one entry and then flies a
//! scenario through the unchanged generic layers (scenario loader, run loop). Reference: the
//! exact solution x(t) = x0 + v0 t + (a + F/m) t^2 / 2 (RK4 integrates a quadratic exactly:
//! tolerance 1e-9 m).
#include <gtest/gtest.h>

#include "fdyn/io/errors.hpp"
#include "fdyn/models/registry.hpp"
#include "fdyn/sim/runner.hpp"
#include "../support/test_util.hpp"

namespace fdyn {
namespace {

// ---- the test's "model folder": vehicle, loader, controller, kit -------------------------------
class LineMass final : public Vehicle {
 public:
  LineMass(double mass, double accel) : m_(mass), a_(accel) {}
  std::string type() const override { return "line_mass"; }
  std::string name() const override { return "test mass"; }
  const std::vector<Signal>& states() const override { return states_; }
  const std::vector<Signal>& inputs() const override { return inputs_; }
  const std::vector<Signal>& outputs() const override { return states_; }
  Vec initial_state(const InitialCondition& ic, const Environment&) const override {
    Vec x(2);
    x << ic.position_g.y(), ic.velocity_g ? ic.velocity_g->y() : 0.0;
    return x;
  }
  Vec default_input() const override { return Vec::Zero(1); }
  void derivatives(double, const Vec& x, const Vec& u, const Environment&, Vec& xdot) const override {
    xdot[0] = x[1];
    xdot[1] = a_ + u[0] / m_;
  }
  void output(double, const Vec& x, const Vec&, const Environment&, Vec& y) const override { y = x; }

 private:
  double m_, a_;
  std::vector<Signal> states_{{"h", "m"}, {"v", "m/s"}}, inputs_{{"force", "N"}};
};

VehiclePtr load_line_mass(const ConfigNode& root) {
  root.expect_keys({"type", "mass", "acceleration"});
  return std::make_shared<LineMass>(root["mass"].positive(Dim::mass), root.number_or("acceleration", 0.0));
}

class ConstantForce final : public Controller {
 public:
  explicit ConstantForce(double f) : f_(f) {}
  double period() const override { return 0.1; }
  Vec initial_state(double, const Vec&, const Vec&, const Vec&) const override { return Vec(0); }
  void update(double, const Vec&, const Vec&, Vec&, Vec& u) const override { u[0] = f_; }
  const std::vector<Signal>& outputs() const override { return none_; }
  void output(double, const Vec&, Vec&) const override {}

 private:
  double f_;
  std::vector<Signal> none_;
};

std::shared_ptr<const Controller> load_constant_force(const ConfigNode& n, const Vehicle&,
                                                      const std::optional<ConfigNode>&) {
  n.expect_keys({"type", "force"});
  return std::make_shared<ConstantForce>(n["force"].number(Dim::force));
}

ModelKit line_mass_kit() {
  ModelKit k{"line_mass", "a point mass on a vertical line (test only)", &load_line_mass};
  k.controllers = {{"constant_force", "holds the force input", &load_constant_force}};
  k.acmi_model = "Misc+Test";
  return k;
}

// ---- the registry: the shipped kits plus one line ---------------------------------------------
ModelRegistry test_registry() {
  std::vector<ModelKit> kits = model_registry().vehicles();
  kits.push_back(line_mass_kit());  // the one registry line of the new vehicle type
  return ModelRegistry(kits, model_registry().studies());
}

TEST(ModelKit, NewVehicleTypeFliesThroughTheGenericLayers) {
  const ModelRegistry reg = test_registry();
  test::TempDir d;
  d.write("mass.yaml", "type: line_mass\nmass: 2\nacceleration: -9.0\n");
  d.write("push.yaml", "type: constant_force\nforce: 4\n");
  const auto sc = d.write("fly.yaml",
                          "vehicle: mass.yaml\nduration: 2\noutput_rate: 10\n"
                          "integrator: {method: rk4, step: 0.01}\n"
                          "initial: {position_g: [0, 100, 0], velocity_g: [0, 3, 0]}\n"
                          "controller: push.yaml\n");
  const Scenario s = load_scenario(sc, reg);
  EXPECT_EQ(reg.kit_of(*s.vehicle).name, std::string("line_mass"));
  EXPECT_STREQ(reg.kit_of(*s.vehicle).acmi_model, "Misc+Test");
  const RunResult r = simulate(*s.vehicle, s.environment, s.x0, s.u0, s.controllers, s.run);
  const double acc = -9.0 + 4.0 / 2.0;
  ASSERT_EQ(r.history.rows(), 21u);
  for (std::size_t k = 0; k < r.history.rows(); ++k) {
    const double t = r.history.at(k, 0);
    EXPECT_NEAR(r.history.at(k, 1), 100.0 + 3.0 * t + 0.5 * acc * t * t, 1e-9) << "t = " << t;
    EXPECT_NEAR(r.history.at(k, 2), 3.0 + acc * t, 1e-9) << "t = " << t;
  }
  // The shipped types are still there, through the same registry.
  EXPECT_NE(reg.find("tiltrotor"), nullptr);
  EXPECT_NE(reg.find_study("high_alpha"), nullptr);
}

TEST(ModelKit, UnknownTypesNameTheKnownOnes) {
  const ModelRegistry reg = test_registry();
  test::TempDir d;
  const auto v = d.write("v.yaml", "type: line_mas\nmass: 1\n");
  try {
    reg.load_vehicle(v);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("unknown vehicle type 'line_mas'"), std::string::npos) << m;
    EXPECT_NE(m.find("did you mean 'line_mass'"), std::string::npos) << m;
    EXPECT_NE(m.find("tiltrotor"), std::string::npos) << m;
  }
  // The shipped registry does not know the test's type: nothing global was changed.
  EXPECT_EQ(model_registry().find("line_mass"), nullptr);
  EXPECT_THROW(model_registry().load_vehicle(d.write("w.yaml", "type: line_mass\nmass: 1\n")), InputError);
  // A controller type of no kit.
  d.write("m.yaml", "type: line_mass\nmass: 1\n");
  d.write("c.yaml", "type: constant_forse\nforce: 1\n");
  const auto sc = d.write("s.yaml", "vehicle: m.yaml\nduration: 1\ncontroller: c.yaml\n");
  try {
    load_scenario(sc, reg);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("unknown controller type 'constant_forse'"), std::string::npos) << m;
    EXPECT_NE(m.find("tiltrotor_autopilot"), std::string::npos) << m;
  }
}

TEST(ModelKit, RegistryRejectsDuplicates) {
  std::vector<ModelKit> kits = model_registry().vehicles();
  kits.push_back(kits.front());
  EXPECT_THROW(ModelRegistry(kits, {}), std::logic_error);
}

TEST(ModelKit, TrimWithoutHookIsABadInput) {
  const ModelRegistry reg = test_registry();
  test::TempDir d;
  d.write("m.yaml", "type: line_mass\nmass: 1\n");
  const auto sc = d.write("s.yaml", "vehicle: m.yaml\nduration: 1\ninitial: {trim: {speed: 10}}\n");
  try {
    load_scenario(sc, reg);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'line_mass' has no trim"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fdyn
