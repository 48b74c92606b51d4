// Earth models: geodetic <-> ECEF against GeographicLib (an independent implementation of
// Karney's exact conversions), gravitation against closed forms, and round-Earth flight
// against conservation laws.
#include <GeographicLib/Geocentric.hpp>
#include <gtest/gtest.h>

#include <cmath>

#include "fdyn/models/registry.hpp"
#include "fdyn/models/rigid_body/earth_centred.hpp"
#include "fdyn/env/earth.hpp"
#include "fdyn/sim/runner.hpp"
#include "fdyn/sim/scenario.hpp"
#include "../support/test_util.hpp"

namespace fdyn {
namespace {

TEST(EarthGeodesy, MatchesGeographicLibBothWays) {
  const Earth e = Earth::wgs84();
  const GeographicLib::Geocentric gl(kWgs84SemiMajor, kWgs84Flattening);
  for (double lat : {-89.999, -60.0, -33.3, -1e-7, 0.0, 12.5, 45.0, 71.0, 89.9999})
    for (double lon : {-179.0, -90.0, 0.0, 33.0, 120.0, 180.0})
      for (double h : {-400.0, 0.0, 9144.0, 80000.0, 4.0e5}) {
        double X, Y, Z;
        gl.Forward(lat, lon, h, X, Y, Z);
        const Vec3 r = e.ecef_from_geodetic({deg2rad(lat), deg2rad(lon), h});
        // Reference: GeographicLib; tolerance 1e-8 m (double rounding at 6.4e6 m is ~1e-9 m).
        EXPECT_NEAR(r.x(), X, 1e-8);
        EXPECT_NEAR(r.y(), Y, 1e-8);
        EXPECT_NEAR(r.z(), Z, 1e-8);
        double lat2, lon2, h2;
        gl.Reverse(X, Y, Z, lat2, lon2, h2);
        const Geodetic g = e.geodetic_from_ecef(Vec3(X, Y, Z));
        // 1e-11 deg is 1 micrometre on the ground; height to 1e-7 m.
        EXPECT_NEAR(rad2deg(g.latitude), lat2, 1e-11) << lat << " " << lon << " " << h;
        if (std::abs(lat) < 89.99) {
          EXPECT_NEAR(std::remainder(rad2deg(g.longitude) - lon2, 360.0), 0.0, 1e-11);
        }
        EXPECT_NEAR(g.altitude, h2, 1e-7) << lat << " " << lon << " " << h;
      }
}

TEST(EarthGravity, InverseSquareAndJ2ClosedForms) {
  Earth s;
  s.shape = Earth::Shape::sphere;
  const Vec3 r(7.0e6, 0.0, 0.0);
  EXPECT_NEAR(s.gravitation(r).x(), -kWgs84Gm / 4.9e13, 1e-12);
  const Earth e = Earth::wgs84();
  // J2 on the equator: g = GM/r^2 (1 + 3/2 J2 (a/r)^2); at the pole: GM/r^2 (1 - 3 J2 (a/r)^2).
  const double a = kWgs84SemiMajor, J2 = kWgs84J2, gm = kWgs84Gm;
  EXPECT_NEAR(e.gravitation(Vec3(a, 0, 0)).norm(), gm / (a * a) * (1 + 1.5 * J2), 1e-12);
  const double b = 6.4e6;
  EXPECT_NEAR(e.gravitation(Vec3(0, 0, b)).norm(), gm / (b * b) * (1 - 3 * J2 * (a / b) * (a / b)), 1e-12);
  // Gravity (with the centrifugal term) at the equator on the surface: WGS-84 normal gravity
  // 9.7803253359 m/s^2 (NIMA TR8350.2 table 3.4); J2 alone reproduces it to about 2e-4 m/s^2.
  EXPECT_NEAR(e.gravity(Vec3(a, 0, 0)).norm(), 9.7803253359, 3e-4);
}

TEST(EarthCentred, NonRotatingVacuumOrbitConservesEnergyAndMomentum) {
  // A body in a circular orbit 80 km above a non-rotating spherical Earth, inverse-square
  // gravitation, no aerodynamics: energy and angular momentum are conserved (two-body problem).
  test::TempDir d;
  d.write("v.yaml", "type: rigid_body\nmass_properties: {mass: 1, inertia: {Ixx: 1, Iyy: 1, Izz: 1}}\naerodynamics: none\n"
                    "limits: {max_speed: 10000}\n");
  const double R = 6371000.0, h = 80000.0, v = std::sqrt(kWgs84Gm / (R + h));
  d.write("s.yaml", "vehicle: v.yaml\nduration: 600 s\noutput_rate: 1\nintegrator: {method: rk4, step: 1}\n"
                    "environment: {earth: {shape: sphere, rotating: false, radius: 6371000}}\n"
                    "geo_origin: {latitude: 0, longitude: 0, altitude: 0}\n"
                    "initial: {position_g: [0, 80000, 0], velocity_g: [0, 0, " + std::to_string(v) + "]}\n");
  const Scenario s = load_scenario(d.path() / "s.yaml");
  const RunResult r = simulate(*s.vehicle, s.environment, s.x0, s.u0, s.controllers, s.run);
  const Vec& x = r.x_final;
  const Vec3 rr(x[0], x[1], x[2]), vv(x[3], x[4], x[5]);
  const double E0 = 0.5 * v * v - kWgs84Gm / (R + h), E1 = 0.5 * vv.squaredNorm() - kWgs84Gm / rr.norm();
  EXPECT_NEAR(E1, E0, 1e-6 * std::abs(E0));
  EXPECT_NEAR(rr.cross(vv).norm(), (R + h) * v, 1e-6 * (R + h) * v);
  // Circular orbit: the altitude stays at 80 km (RK4 with 1 s steps, 1 m).
  const int ia = s.vehicle->output_index("altitude_msl");
  ASSERT_GE(ia, 0);
  for (std::size_t k = 0; k < r.history.rows(); ++k) EXPECT_NEAR(r.history.at(k, ia + 1), h, 1.0);
}

TEST(EarthCentred, BodyAtRestOnRotatingEarthStaysAtRest) {
  // A body held nowhere, released at rest relative to the Earth at the equator, 0 m: after 1 s
  // it has fallen g t^2/2 with g = gravitation - centrifugal; its Earth-relative velocity stays vertical
  // to first order (Coriolis deflection eastward 1/3 omega g t^3 cos(lat) ~ 2.4e-4 m).
  test::TempDir d;
  d.write("v.yaml", "type: rigid_body\nmass_properties: {mass: 1, inertia: {Ixx: 1, Iyy: 1, Izz: 1}}\naerodynamics: none\n");
  d.write("s.yaml", "vehicle: v.yaml\nduration: 1 s\noutput_rate: 10\nintegrator: {method: rk4, step: 0.01}\n"
                    "environment: {earth: wgs84}\ngeo_origin: {latitude: 0, longitude: 0, altitude: 0}\n"
                    "initial: {position_g: [0, 1000, 0], velocity_g: [0, 0, 0], rates_relative_to: earth}\n");
  const Scenario s = load_scenario(d.path() / "s.yaml");
  const RunResult r = simulate(*s.vehicle, s.environment, s.x0, s.u0, s.controllers, s.run);
  const auto& H = r.history;
  const std::size_t last = H.rows() - 1;
  const double g = Earth::wgs84().gravity(Earth::wgs84().ecef_from_geodetic({0, 0, 1000})).norm();
  EXPECT_NEAR(H.at(last, H.find("altitude_msl")), 1000.0 - 0.5 * g, 1e-3);
  EXPECT_NEAR(H.at(last, H.find("V_down")), g, 1e-3);
  const double east = kWgs84RotationRate * g / 3.0;  // [m] after 1 s
  EXPECT_NEAR(H.at(last, H.find("z_g")), east, 2e-5);
  // At rest relative to the Earth: the Euler angles stay zero.
  EXPECT_NEAR(H.at(last, H.find("gamma")), 0.0, 1e-8);
  EXPECT_NEAR(H.at(last, H.find("theta")), 0.0, 1e-8);
}

TEST(EarthBadInput, NamesTheField) {
  test::TempDir d;
  d.write("v.yaml", "type: rigid_body\nmass_properties: {mass: 1, inertia: {Ixx: 1, Iyy: 1, Izz: 1}}\n");
  d.write("s.yaml", "vehicle: v.yaml\nduration: 1 s\nenvironment: {earth: {shape: oblate}}\n");
  const auto r = test::run_fdyn("run '" + (d.path() / "s.yaml").string() + "' --out '" + (d.path() / "o").string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("shape"), std::string::npos) << r.output;
  d.write("s2.yaml", "vehicle: v.yaml\nduration: 1 s\nenvironment: {earth: wgs84, gravity: constant}\n");
  const auto r2 = test::run_fdyn("run '" + (d.path() / "s2.yaml").string() + "' --out '" + (d.path() / "o").string() + "'");
  EXPECT_EQ(r2.exit_code, 2) << r2.output;
  EXPECT_NE(r2.output.find("gravity"), std::string::npos) << r2.output;
}

}  // namespace
}  // namespace fdyn
