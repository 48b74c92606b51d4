//! Unit tests of the fuselage component (src/fdyn/aero/fuselage.*).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "fdyn/aero/fuselage.hpp"
#include "../support/test_util.hpp"

namespace fdyn {
namespace {

FuselageParams body(double tail_ratio = 0.15) {
  FuselageParams p;
  p.length = 9.6;
  p.width = 1.5;
  p.height = 1.6;
  p.nose_length = 2.0;
  p.tail_length = 4.5;
  p.tail_width_ratio = tail_ratio;
  p.nose_b = Vec3(4.0, 0.0, 0.0);
  p.stations = 40;
  p.finalize();
  return p;
}

AirframeKinematics flow(double V, double alpha, double beta) {
  AirframeKinematics k;
  k.v_air_b = V * Vec3(std::cos(alpha) * std::cos(beta), -std::sin(alpha) * std::cos(beta), std::sin(beta));
  return k;
}

TEST(AeroFuselage, MunkFactorMatchesTabulatedSpheroidValues) {
  // Reference: Munk's k2 - k1 for prolate spheroids (DATCOM Fig. 4.2.1.1-20a; Lamb sec. 373):
  // l/d = 4: k1 = 0.082, k2 = 0.860; l/d = 10: k1 = 0.021, k2 = 0.960. Tolerance 0.005.
  EXPECT_NEAR(munk_k2_minus_k1(4.0), 0.860 - 0.082, 0.005);
  EXPECT_NEAR(munk_k2_minus_k1(10.0), 0.960 - 0.021, 0.005);
  EXPECT_EQ(munk_k2_minus_k1(1.0), 0.0);
}

TEST(AeroFuselage, MunkMomentOfAClosedBody) {
  // Reference: slender-body theory, M = q (k2 - k1) Vol sin(2 alpha), nose up, for a closed
  // body without crossflow drag; no net normal force. Tolerance 1 % (station discretisation).
  auto p = body(0.0);
  p.cdc = 0.0;
  p.finalize();
  const double V = 50, a = deg2rad(4), q = 0.5 * 1.225 * V * V;
  const auto L = fuselage_loads(p, flow(V, a, 0.0));
  const double expected = q * p.k21 * p.volume * std::sin(2 * a);
  EXPECT_NEAR(L.moment_b.z(), expected, 0.01 * expected);
  EXPECT_NEAR(L.force_b.y(), 0.0, 1e-9 * q);
  // Same in yaw: beta > 0 gives a destabilising (nose-left, +M_y) moment.
  const auto S = fuselage_loads(p, flow(V, 0.0, a));
  EXPECT_NEAR(S.moment_b.y(), expected, 0.01 * expected);
}

TEST(AeroFuselage, SymmetryDragAndCrossflowDamping) {
  const auto p = body();
  const auto z = fuselage_loads(p, flow(60, 0.0, 0.0));
  EXPECT_LT(z.force_b.x(), 0.0);
  EXPECT_NEAR(z.force_b.y(), 0.0, 1e-9);
  EXPECT_NEAR(z.force_b.z(), 0.0, 1e-9);
  EXPECT_NEAR(z.moment_b.norm(), 0.0, 1e-9);
  const auto a = fuselage_loads(p, flow(60, deg2rad(10), deg2rad(6)));
  const auto b = fuselage_loads(p, flow(60, deg2rad(10), deg2rad(-6)));
  EXPECT_NEAR(a.force_b.z(), -b.force_b.z(), 1e-9);
  EXPECT_NEAR(a.force_b.y(), b.force_b.y(), 1e-9);
  EXPECT_GT(a.force_b.y(), 0.0);  // normal force up at positive alpha
  EXPECT_LT(a.force_b.z(), 0.0);  // side force opposes sideslip
  // Hover-like crossflow with a pitch rate: crossflow drag opposes the rotation.
  AirframeKinematics k;
  k.v_air_b = Vec3(0.0, 0.0, 0.0);
  k.omega_b = Vec3(0, 0, 0.5);
  EXPECT_LT(fuselage_loads(p, k).moment_b.z(), 0.0);
  k.omega_b = Vec3(0, 0.5, 0);
  EXPECT_LT(fuselage_loads(p, k).moment_b.y(), 0.0);
}

// The two-lane form against one station at a time in station order (the same operations per
// station, summed as they come): equal bit for bit, for even and odd station counts, in random
// flows with rotation and an offset CG.
TEST(AeroFuselage, TwoLaneFormEqualsOneStationAtATime) {
  test::Uniform uni{99};
  for (int stations : {4, 5, 23, 24, 39, 40}) {
    FuselageParams p = body();
    p.nose_b = Vec3(4.0, 0.3, -0.2);
    p.stations = stations;
    p.finalize();
    for (int trial = 0; trial < 200; ++trial) {
      AirframeKinematics k;
      k.v_air_b = Vec3(60.0 * uni(), 20.0 * uni(), 20.0 * uni());
      k.omega_b = Vec3(uni(), uni(), uni());
      k.cg_b = Vec3(0.5 * uni(), 0.2 * uni(), 0.2 * uni());
      k.density = 1.0 + 0.2 * uni();
      const double rho = k.density;
      const double dcy = -k.omega_b.z(), dcz = k.omega_b.y();
      const double pot_per_u = -rho * p.k21, cf_per_c = -0.5 * rho * p.eta_cf * p.cdc;
      const Vec3 &va = k.v_air_b, &om = k.omega_b;
      const double ay = p.nose_b.y() - k.cg_b.y(), az = p.nose_b.z() - k.cg_b.z();
      double fy_sum = 0.0, fz_sum = 0.0, mx = 0.0, my = 0.0, mz = 0.0;
      for (int i = 0; i < stations; ++i) {
        const double ax = p.x[i] - k.cg_b.x();
        const double u = va.x() + (om.y() * az - om.z() * ay);
        const double cy = va.y() + (om.z() * ax - om.x() * az), cz = va.z() + (om.x() * ay - om.y() * ax);
        const double c = std::sqrt(cy * cy + cz * cz);
        const double pot = pot_per_u * u, cf = cf_per_c * c;
        const double Fy = (pot * (p.dAds[i] * cy + p.A[i] * dcy) + cf * p.w[i] * cy) * p.dx[i];
        const double Fz = (pot * (p.dAds[i] * cz + p.A[i] * dcz) + cf * p.h[i] * cz) * p.dx[i];
        fy_sum += Fy;
        fz_sum += Fz;
        mx += ay * Fz - az * Fy;
        my += az * 0.0 - ax * Fz;
        mz += ax * Fy - ay * 0.0;
      }
      const AeroLoads got = fuselage_loads(p, k);
      // The nose drag added to both forms alike.
      const Vec3 vc = k.point_velocity(p.nose_b);
      const Vec3 Fx(-0.5 * rho * p.cx0 * p.frontal_area * vc.norm() * vc.x(), 0.0, 0.0);
      const Vec3 force = Vec3(0.0, fy_sum, fz_sum) + Fx;
      const Vec3 moment = Vec3(mx, my, mz) + (p.nose_b - k.cg_b).cross(Fx);
      for (int j = 0; j < 3; ++j) {
        ASSERT_EQ(got.force_b(j), force(j)) << stations << " stations, trial " << trial << ", force " << j;
        ASSERT_EQ(got.moment_b(j), moment(j)) << stations << " stations, trial " << trial << ", moment " << j;
      }
    }
  }
}

}  // namespace
}  // namespace fdyn
