// Wind varying with height (environment: wind_profile, env/environment.hpp) against analytic
// solutions: the profile's interpolation, a body climbing through the shear (kinematics of the
// air-relative velocity) and a body relaxing to the local wind under quadratic drag.
#include <gtest/gtest.h>

#include <cmath>

#include "../support/test_util.hpp"
#include "fdyn/env/environment.hpp"
#include "fdyn/io/errors.hpp"
#include "fdyn/models/registry.hpp"
#include "fdyn/sim/runner.hpp"
#include "fdyn/sim/scenario.hpp"

using namespace fdyn;

namespace {
// Linear shear used below: east wind w(h) = 2 + 0.01 h [m/s] between 0 and 2000 m, north 1 m/s.
constexpr double kW0 = 2.0, kDwDh = 0.01, kHmax = 2000.0;
double shear(double h) { return kW0 + kDwDh * std::clamp(h, 0.0, kHmax); }
const char* kShearCsv = "height,east\n# test profile\n0,2\n1000,12\n2000,22\n";
}  // namespace

TEST(WindProfile, InterpolatesLinearlyAndHoldsTheEnds) {
  test::TempDir d;
  d.write("shear.csv", kShearCsv);
  const auto f = d.write("env.yaml",
                         "wind_profile:\n  east: {csv: shear.csv, x_column: height, y_column: east}\n"
                         "  north: {x: [0, 3280.84 ft], y: [1, 1]}\n");
  const Environment e = read_environment(ConfigNode::load_file(f));
  for (double h : {-50.0, 0.0, 137.0, 999.0, 1000.0, 1500.5, 2000.0, 2500.0}) {
    const Vec3 w = e.wind_at(3.0, Vec3(10.0, h, -4.0));
    EXPECT_NEAR(w.z(), shear(h), 1e-12) << h;  // exact: the profile is linear
    EXPECT_NEAR(w.x(), 1.0, 1e-12);
    EXPECT_EQ(w.y(), 0.0);
  }
}

TEST(WindProfile, BadProfileNamesTheField) {
  test::TempDir d;
  d.write("bad.csv", "height,east\n0,1\n10,x\n");
  const auto f1 = d.write("e1.yaml", "wind_profile: {}\n");
  EXPECT_THROW(read_environment(ConfigNode::load_file(f1)), InputError);
  const auto f2 = d.write("e2.yaml", "wind_profile: {east: {csv: bad.csv, x_column: height, y_column: east}}\n");
  try {
    read_environment(ConfigNode::load_file(f2));
    FAIL() << "expected an input error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:3"), std::string::npos) << e.what();
  }
  const auto f3 = d.write("e3.yaml", "wind_profile: {west: {x: [0, 1], y: [1, 1]}}\n");
  EXPECT_THROW(read_environment(ConfigNode::load_file(f3)), InputError);
}

// A body without aerodynamics climbing at c = 10 m/s from 100 m (no gravity): its airspeed is
// |(0, c, 0) - w(h(t))| with h(t) = 100 + c t, exactly, at every output row.
TEST(WindProfile, ClimbingBodySeesTheWindOfItsCurrentHeight) {
  test::TempDir d;
  d.write("shear.csv", kShearCsv);
  d.write("body.yaml",
          "type: rigid_body\nmass_properties: {mass: 5, inertia: {Ixx: 0.02, Iyy: 0.02, Izz: 0.02}}\naerodynamics: none\n");
  const auto sc = d.write("climb.yaml",
                          "vehicle: body.yaml\nduration: 150\noutput_rate: 1\nintegrator: {method: rk4, step: 0.1}\n"
                          "environment:\n  gravity: none\n  wind_profile: {east: {csv: shear.csv, x_column: height, y_column: east}}\n"
                          "initial: {position_g: [0, 100, 0], velocity_g: [0, 10, 0]}\n");
  const Scenario s = load_scenario(sc);
  const RunResult r = simulate(*s.vehicle, s.environment, s.x0, s.u0, s.controllers, s.run);
  const auto t = r.history.column("t"), V = r.history.column("V"), h = r.history.column("y_g");
  ASSERT_EQ(t.size(), 151u);
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double hi = 100.0 + 10.0 * t[i];
    EXPECT_NEAR(h[i], hi, 1e-9);
    EXPECT_NEAR(V[i], std::hypot(10.0, shear(hi)), 1e-9) << "t = " << t[i];  // crosses the 1000 m breakpoint and the top
  }
}

// The NESC sphere (C_D = 0.1, S = 0.1963495 ft^2, 1 slug) released at rest at 1500 m without
// gravity: it stays at that height and its relative velocity u = v - w decays as
// du/dt = -k |u| u, k = rho S C_D / (2 m), so v_east(t) = w (1 - 1 / (1 + k w t)), w = w(1500 m).
TEST(WindProfile, SphereRelaxesToTheWindOfItsHeight) {
  test::TempDir d;
  d.write("shear.csv", kShearCsv);
  const std::string veh = test::source_path("data/vehicles/nesc/sphere.yaml").string();
  const auto sc = d.write("drag.yaml",
                          "vehicle: '" + veh + "'\nduration: 60\noutput_rate: 1\nintegrator: {method: rk4, step: 0.01}\n"
                          "environment:\n  gravity: none\n  wind_profile: {east: {csv: shear.csv, x_column: height, y_column: east}}\n"
                          "initial: {position_g: [0, 1500, 0], velocity_g: [0, 0, 0]}\n");
  const Scenario s = load_scenario(sc);
  const RunResult r = simulate(*s.vehicle, s.environment, s.x0, s.u0, s.controllers, s.run);
  const double ft = 0.3048, slug = 0.45359237 * 9.80665 / 0.3048;
  const double k = s.environment.atmosphere.at(1500.0).density * 0.1963495 * ft * ft * 0.1 / (2.0 * slug);
  const double w = shear(1500.0);
  const auto t = r.history.column("t"), vz = r.history.column("V_z"), h = r.history.column("y_g");
  ASSERT_EQ(t.size(), 61u);
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_NEAR(h[i], 1500.0, 1e-9);
    EXPECT_NEAR(vz[i], w * (1.0 - 1.0 / (1.0 + k * w * t[i])), 1e-6 * w) << "t = " << t[i];
  }
  EXPECT_GT(vz.back(), 0.05 * w);  // the drag really acted (k w t = 0.068 at the end)
}
