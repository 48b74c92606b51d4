//! Physics tests of the paper-000 tiltrotor (src/fdyn/vehicle/tiltrotor.*), data file
//! data/vehicles/tiltrotor_paper000.yaml.
#include <gtest/gtest.h>

#include <cmath>

#include "fdyn/sim/integrator.hpp"
#include "fdyn/models/tiltrotor/tiltrotor_trim.hpp"
#include "../support/tiltrotor_fixture.hpp"
#include "fdyn/models/registry.hpp"

namespace fdyn {
namespace {

const std::filesystem::path& kFile = test::kTiltrotorFile;
const TiltrotorVehicle& averaged() { return test::tiltrotor_averaged(); }

Environment still_air() {
  Environment env;
  return env;
}

TEST(TiltrotorModel, LoadsThroughTheRegistryAndEvaluatesIndividualBlades) {
  const VehiclePtr v = load_vehicle(kFile);
  ASSERT_EQ(v->type(), "tiltrotor");
  Environment env;
  InitialCondition ic;
  const Vec x = v->initial_state(ic, env);
  ASSERT_EQ(x.size(), static_cast<Eigen::Index>(v->states().size()));
  Vec xd(x.size()), y;
  v->derivatives(0.0, x, v->default_input(), env, xd);
  EXPECT_TRUE(xd.allFinite());
  v->output(0.0, x, v->default_input(), env, y);
  ASSERT_EQ(y.size(), static_cast<Eigen::Index>(v->outputs().size()));
  EXPECT_NEAR(y(v->output_index("delta_nacelle")), 90.0, 1e-12);
  EXPECT_GT(y(v->output_index("thrust_left")), 0.0);
  EXPECT_NEAR(y(v->output_index("thrust_left")), y(v->output_index("thrust_right")),
              0.02 * y(v->output_index("thrust_left")));
}

// The cheap standard_output (used when the controllers read only the standard columns) gives the
// same first kStandardOutputCount columns as the full output, bit for bit, in a wind.
TEST(TiltrotorModel, CheapOutputsEqualTheFullOutputsColumns) {
  const VehiclePtr v = load_vehicle(kFile);
  Environment env;
  env.wind_g = Vec3(3.0, -1.0, 4.0);
  InitialCondition ic;
  ic.airspeed = 30.0;
  const Vec x = v->initial_state(ic, env);
  Vec y_full, y_std;
  v->output(1.0, x, v->default_input(), env, y_full);
  v->standard_output(1.0, x, v->default_input(), env, y_std);
  ASSERT_EQ(y_std.size(), y_full.size());
  ASSERT_GE(v->cheap_output_count(), kStandardOutputCount);
  EXPECT_EQ(v->outputs()[kStandardOutputCount].name, "delta_nacelle");
  for (int i = 0; i < v->cheap_output_count(); ++i) EXPECT_EQ(y_std(i), y_full(i)) << v->outputs()[i].name;
}

// Reference: the central difference of the tensor itself, (J(d + h) - J(d - h)) / 2h with h = 1e-5 rad
// (truncation ~ h^2 |d3J/dd3|/6 ~ 1e-8, round-off ~ 1e-16 |J| / h ~ 1e-7 kg m^2/rad); the exact
// derivative must agree to 1e-6 kg m^2/rad in every element, across the nacelle range.
TEST(TiltrotorModel, InertiaRateIsTheDerivativeOfTheTensor) {
  const auto& v = averaged();
  const double h = 1e-5;
  for (double d : {0.0, 0.3, 0.8, 1.2, 0.5 * kPi}) {
    Vec3 cg, cgp, cgm;
    Mat3 J, Jp, Jm, dJ;
    v.mass_at(d, cg, J, &dJ);
    v.mass_at(d + h, cgp, Jp);
    v.mass_at(d - h, cgm, Jm);
    const Mat3 fd = (Jp - Jm) / (2.0 * h);
    EXPECT_GT(fd.cwiseAbs().maxCoeff(), 10.0);  // the nacelles do move the inertia
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(dJ(i, j), fd(i, j), 1e-6) << "delta " << d << " (" << i << "," << j << ")";
    Vec3 cg2;
    Mat3 J2;
    v.mass_at(d, cg2, J2);
    EXPECT_EQ(J2, J);  // the derivative does not change the tensor
  }
}

// The CG is affine in (cos, sin) of the nacelle angle and the tensor a quadratic form in them, so
// their expansion in 1, cos, sin, cos^2, cos sin (fitted at five angles) is exact: it must equal
// the direct sum over the nacelles' point masses and own inertia at every other angle, inside and
// outside the nacelle range, to round-off (1e-13 m; 1e-9 kg m^2 on a tensor of ~5000 kg m^2).
TEST(TiltrotorModel, MassExpansionEqualsTheDirectSum) {
  const auto& v = averaged();
  for (int i = 0; i <= 60; ++i) {
    const double d = -0.5 + 2.5 * i / 60.0;
    Vec3 cg, cg_ref;
    Mat3 J, J_ref;
    v.mass_at(d, cg, J);
    v.mass_direct(d, cg_ref, J_ref);
    EXPECT_LT((cg - cg_ref).cwiseAbs().maxCoeff(), 1e-13) << "delta " << d;
    EXPECT_LT((J - J_ref).cwiseAbs().maxCoeff(), 1e-9) << "delta " << d;
    EXPECT_EQ(J, J.transpose()) << "delta " << d;
  }
}

TEST(TiltrotorModel, MassPropertiesFollowTheNacelles) {
  const auto& v = averaged();
  Vec3 cg;
  Mat3 J;
  v.mass_at(0.0, cg, J);
  // Paper 000 inertia in airplane configuration, about the CG (the structural origin).
  EXPECT_NEAR(cg.norm(), 0.0, 1e-12);
  EXPECT_NEAR(J(0, 0), 4678, 1e-9);
  EXPECT_NEAR(J(1, 1), 5557, 1e-9);
  EXPECT_NEAR(J(2, 2), 1959, 1e-9);
  EXPECT_NEAR(J(0, 1), -220, 1e-9);
  v.mass_at(0.5 * kPi, cg, J);
  // Helicopter mode: nacelle CGs 0.55 m from the pivot swing from ahead to above it:
  // shift = 2 m_n l (cos d - 1, sin d) / m = 2*170*0.55*(-1, 1)/2085.
  const double d = 2 * 170 * 0.55 / 2085.0;
  EXPECT_NEAR(cg.x(), -d, 1e-12);
  EXPECT_NEAR(cg.y(), d, 1e-12);
  EXPECT_NEAR(cg.z(), 0.0, 1e-12);
  EXPECT_NEAR(J(0, 2), 0.0, 1e-9);  // symmetry of the plane OXY is kept
  EXPECT_NEAR(J(1, 2), 0.0, 1e-9);
  EXPECT_GT(J(0, 0), 4678);         // nacelles up, farther from the X axis... and the wing-tip
}

TEST(TiltrotorTrim, HoverIsSymmetricAndPowerMatchesMomentumTheory) {
  const auto& v = averaged();
  const Environment env = still_air();
  TiltrotorTrimSpec s;
  s.delta = 0.5 * kPi;
  const auto r = trim_tiltrotor(v, env, s);
  ASSERT_TRUE(r.converged) << r.message << " residual " << r.residual;
  EXPECT_LE(r.residual, 1e-8);
  // Symmetric: zero lateral controls and bank in still air (within 1e-6).
  EXPECT_NEAR(r.u(tr::kDiffCollective), 0.0, 1e-6);
  EXPECT_NEAR(r.u(tr::kDiffCyclic), 0.0, 1e-6);
  EXPECT_NEAR(rad2deg(RigidBodyState::from(r.x.data()).euler().gamma), 0.0, 1e-6);
  const auto& e = r.eval;
  const double T = e.rotor[0].thrust + e.rotor[1].thrust;
  const double W = v.params().mass * env.gravity.at(0.0);
  // Force balance: thrust = weight + wing download (airframe vertical force), 0.5 %.
  const double airframe_y = e.wing.force_b.y() + e.htail.force_b.y() + e.fuselage.force_b.y();
  EXPECT_NEAR(T, W - airframe_y, 0.005 * W);
  const double download = -e.wing.force_b.y() / T;
  EXPECT_GT(download, 0.03);  // model value 5.2 %; the XV-15's ~ 8-12 % with a larger wing under the disk
  EXPECT_LT(download, 0.18);
  // Momentum theory (Leishman eq. 2.x): P = T^1.5 / sqrt(2 rho A) / FM per rotor, FM of the
  // isolated rotor at the same collective from its own steady solution. Tolerance 5 %.
  const RotorModel& rm = *v.params().rotor[0];
  RotorInput in;
  in.omega = e.omega;
  in.collective = e.collective[0];
  in.specific_force_s = Vec3(0, env.gravity.at(0.0), 0);
  const auto iso = solve_steady(rm, in);
  const double rho = env.atmosphere.at(0.0).density, A = rm.disk_area();
  const double FM = std::pow(iso.loads.thrust, 1.5) / std::sqrt(2 * rho * A) / iso.loads.power;
  const double P_mt = 2.0 * std::pow(0.5 * T, 1.5) / std::sqrt(2 * rho * A) / FM;
  const double P = e.rotor[0].power + e.rotor[1].power;
  EXPECT_NEAR(P, P_mt, 0.05 * P_mt) << "FM " << FM << " P " << P / 1e3 << " kW";
  RecordProperty("hover_power_kW", std::to_string(P / 1e3));
  RecordProperty("hover_download", std::to_string(download));
}

TEST(TiltrotorTrim, AirplaneCruiseThrustBalancesDragWingCarriesWeight) {
  const auto& v = averaged();
  const Environment env = still_air();
  TiltrotorTrimSpec s;
  s.delta = 0.0;
  s.airspeed = 300.0 / 3.6;
  const auto r = trim_tiltrotor(v, env, s);
  ASSERT_TRUE(r.converged) << r.message << " residual " << r.residual;
  const auto& e = r.eval;
  const double W = v.params().mass * env.gravity.at(0.0);
  const Vec3 vb = RigidBodyState::from(r.x.data()).v_b;
  const Vec3 dir = vb.normalized();
  // Thrust along the flight path balances the airframe drag within 2 % of the drag.
  const Vec3 F_air = e.wing.force_b + e.htail.force_b + e.fins.force_b + e.fuselage.force_b + e.nacelles.force_b;
  const Vec3 F_rot = e.rotor_b[0].force_b + e.rotor_b[1].force_b;
  const double D = -F_air.dot(dir), T = F_rot.dot(dir);
  EXPECT_GT(D, 0.0);
  EXPECT_NEAR(T, D, 0.02 * D);
  // The wing carries the weight (lift perpendicular to the path, within 10 % of W; the tail
  // trims the pitching moment).
  const Vec3 up = Vec3(-dir.y(), dir.x(), 0.0);
  EXPECT_NEAR(e.wing.force_b.dot(up), W, 0.10 * W);
  RecordProperty("cruise_power_kW", std::to_string((e.rotor[0].power + e.rotor[1].power) / 1e3));
}

TEST(TiltrotorTrim, HoverTrimStaysPutFor10s) {
  const auto& v = averaged();
  const Environment env = still_air();
  TiltrotorTrimSpec s;
  const auto r = trim_tiltrotor(v, env, s);
  ASSERT_TRUE(r.converged);
  Vec x = r.x;
  const Vec u = r.u;
  auto f = [&](double t, const Vec& xx, Vec& xd) { v.derivatives(t, xx, u, env, xd); };
  Vec xd(x.size());
  const double dt = 0.01;
  for (double t = 0; t < 10.0 - 1e-9; t += dt) {  // RK4 by hand (fixed step)
    Vec k1(x.size()), k2(x.size()), k3(x.size()), k4(x.size());
    f(t, x, k1);
    f(t, x + 0.5 * dt * k1, k2);
    f(t, x + 0.5 * dt * k2, k3);
    f(t, x + dt * k3, k4);
    x += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    v.normalize(x);
  }
  // Drift bounded: an unstable hover (no autopilot) may depart slowly; 10 s from an exact trim
  // must stay within 0.5 m and 0.5 deg.
  EXPECT_LT((x.segment<3>(rb::kPos) - r.x.segment<3>(rb::kPos)).norm(), 0.5);
  const auto e0 = RigidBodyState::from(r.x.data()).euler(), e1 = RigidBodyState::from(x.data()).euler();
  EXPECT_LT(std::abs(rad2deg(e1.theta - e0.theta)), 0.5);
  EXPECT_LT(std::abs(rad2deg(e1.gamma - e0.gamma)), 0.5);
}

}  // namespace
}  // namespace fdyn
