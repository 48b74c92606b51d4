// The shipped F-16 vehicle reads the NASA TP-1538 tables correctly, converted to GOST axes.
// Reference: spot values of the source tables (../shared/data/f16_tp1538/README.md):
// Cz(alpha=0) = -0.025, Cz(10) = -0.750, Cz(40) = -2.328 at beta = 0, dh = 0 (US axes, Z down),
// so the GOST normal-force coefficient C_Y = -Cz.
#include <gtest/gtest.h>

#include "../support/test_util.hpp"
#include "fdyn/models/rigid_body/rigid_body_vehicle.hpp"
#include "fdyn/models/registry.hpp"

using namespace fdyn;

TEST(F16Tabulated, NormalForceMatchesSourceSpotValues) {
  const auto v = std::dynamic_pointer_cast<const RigidBodyVehicle>(load_vehicle(test::source_path("data/vehicles/f16_tabulated.yaml")));
  ASSERT_TRUE(v);
  Environment env;
  env.atmosphere = Atmosphere::constant(1.0);
  for (const auto& [alpha_deg, cz] : std::vector<std::pair<double, double>>{{0, -0.025}, {10, -0.750}, {40, -2.328}}) {
    InitialCondition ic;
    ic.position_g = Vec3(0, 1000, 0);
    ic.airspeed = 100;
    ic.alpha = deg2rad(alpha_deg);
    const Vec x = v->initial_state(ic, env);
    Vec3 F, M;
    v->aero_loads(0, x, v->default_input(), env, F, M);
    const double qS = 0.5 * 1.0 * 100 * 100 * v->params().area;
    EXPECT_NEAR(F.y() / qS, -cz, 1e-9) << "alpha " << alpha_deg;
  }
}
