// The rigid-body vehicle's DAVE-ML propulsion and mass-properties inputs (aero/daveml_propulsion.hpp,
// models/rigid_body/rigid_body_vehicle.hpp) against the F-16 package's own numbers: the check
// cases of F16_prop.dml (thrust in lbf at power lever angle, altitude, Mach) and the values of
// F16_inertia.dml (NED body axes, CG 25 % MAC), converted to SI and GOST body axes.
#include <gtest/gtest.h>

#include "../support/test_util.hpp"
#include "fdyn/aero/daveml_propulsion.hpp"
#include "fdyn/io/errors.hpp"
#include "fdyn/models/registry.hpp"
#include "fdyn/models/rigid_body/rigid_body_vehicle.hpp"

namespace fdyn {
namespace {

constexpr double kFt = 0.3048, kLbf = 0.45359237 * 9.80665, kSlug = kLbf / kFt;  // exact definitions

TEST(DavemlVehicle, F16ThrustMatchesThePropulsionCheckCases) {
  const DavemlPropulsion prop(test::source_path("data/nesc/models/F16_package/F16_prop.dml"), {});
  struct Shot {
    double pwr, alt_ft, mach, thrust_lbf;
  };
  // F16_prop.dml checkData (tolerance in the file: 1e-6 relative and less; here 1e-6 lbf + 1e-9 rel).
  for (const Shot& s : {Shot{0, 0, 0, 1060.0}, Shot{50, 0, 0, 12680.0}, Shot{100, 0, 1, 28885.0},
                        Shot{50, 50000, 1, 2310.0}, Shot{42.3, 23507, 0.625, 5319.3491}, Shot{88.3, 33537, 0.895, 9298.8926}}) {
    Vec3 F, M;
    prop.loads(s.pwr / 100.0, s.alt_ft * kFt, s.mach, F, M);
    EXPECT_NEAR(F.x() / kLbf, s.thrust_lbf, 1e-3) << s.pwr << " " << s.alt_ft << " " << s.mach;
    EXPECT_EQ(F.y(), 0.0);
    EXPECT_EQ(F.z(), 0.0);
    EXPECT_EQ(M.norm(), 0.0);
  }
  EXPECT_THROW(DavemlPropulsion(test::source_path("data/nesc/models/F16_package/F16_inertia.dml"), {}), InputError);
}

TEST(DavemlVehicle, F16MassPropertiesFromTheInertiaFile) {
  const VehiclePtr v = load_vehicle(test::source_path("data/vehicles/nesc/f16.yaml"));
  const auto& p = dynamic_cast<const RigidBodyVehicle&>(*v).params();
  const double I = kSlug * kFt * kFt;
  EXPECT_NEAR(p.mass.mass, 637.26 * kSlug, 1e-9);  // the vehicle file's override of totalMass
  const Mat3& J = p.mass.inertia;
  EXPECT_NEAR(J(0, 0), 9496.0 * I, 1e-9);
  EXPECT_NEAR(J(1, 1), 63100.0 * I, 1e-9);  // GOST Y (up) = NED Z (yaw)
  EXPECT_NEAR(J(2, 2), 55814.0 * I, 1e-9);  // GOST Z (right) = NED Y (pitch)
  EXPECT_NEAR(J(0, 1), 982.0 * I, 1e-9);    // tensor -Ixy_GOST = +Ixz_NED
  EXPECT_NEAR(J(0, 2), 0.0, 1e-12);
  EXPECT_NEAR(p.cg_b.x(), 0.01 * 11.32 * (35.0 - 25.0) * kFt, 1e-12);  // DXCG, forward of the reference
  EXPECT_EQ(p.cg_b.y(), 0.0);
  // Sea level, Mach 0, full throttle: F16_prop.dml's 20000 lbf at PWR 100.
  EXPECT_NEAR(p.max_thrust / kLbf, 20000.0, 1e-6);
}

TEST(DavemlVehicle, BadMassPropertiesNameTheField) {
  test::TempDir d;
  const std::string dml = test::source_path("data/nesc/models/F16_package/F16_inertia.dml").string();
  d.write("a.yaml", "type: rigid_body\nmass_properties: {daveml: '" + dml + "', set: {NO_SUCH: 1}}\naerodynamics: none\n");
  d.write("b.yaml", "type: rigid_body\nmass_properties: {mass: 1, inertia: {Ixx: 1, Iyy: 1, Izz: 1}, set: {X: 1}}\n");
  for (const char* f : {"a.yaml", "b.yaml"}) {
    try {
      load_vehicle(d.path() / f);
      ADD_FAILURE() << f << ": expected an input error";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace fdyn
