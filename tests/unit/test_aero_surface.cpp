//! Unit tests of the lifting-surface component (src/fdyn/aero/lifting_surface.*).
#include "fdyn/build_info.hpp"
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "fdyn/aero/airfoil.hpp"
#include "fdyn/aero/interference.hpp"
#include "fdyn/aero/lifting_surface.hpp"
#include "../support/test_util.hpp"

namespace fdyn {
namespace {

constexpr double kA0 = 6.0;  // [1/rad] section slope used in these tests

LiftingSurfaceParams wing(int strips = 16, double alpha0 = 0.0) {
  LiftingSurfaceParams p;
  p.name = "wing";
  p.airfoil = make_linear_airfoil(kA0, alpha0, deg2rad(15.0), 0.006, 0.004);
  p.area = 13.5;
  p.span = 9.0;
  p.aspect_ratio = 6.0;
  p.oswald = 0.85;
  p.cxa0 = 0.009;
  p.k_profile = 0.006;
  p.strips = strips;
  ControlSurfaceParams ail;
  ail.name = "aileron";
  ail.channel = 0;
  ail.eta_inner = 0.6;
  ail.eta_outer = 1.0;
  ail.chord_ratio = 0.25;
  ail.antisymmetric = true;
  ail.max_deflection = deg2rad(25);
  p.controls.push_back(ail);
  p.finalize();
  return p;
}

AirframeKinematics flow(double V, double alpha, double beta = 0.0) {
  AirframeKinematics k;
  k.v_air_b = V * Vec3(std::cos(alpha) * std::cos(beta), -std::sin(alpha) * std::cos(beta), std::sin(beta));
  k.density = 1.225;
  return k;
}

double lift_coefficient(const LiftingSurfaceParams& p, double alpha, const SurfaceFlow& f = {}) {
  const double V = 50.0;
  const auto r = surface_loads(p, flow(V, alpha), f);
  const double q = 0.5 * 1.225 * V * V;
  // Lift perpendicular to the free stream, in the body XY plane.
  const Vec3 lift_dir(std::sin(alpha), std::cos(alpha), 0.0);
  return r.loads.force_b.dot(lift_dir) / (q * p.area);
}

// Eq. 27 of paper 000 in its own per-degree form.
double eq27_slope_per_rad(double a0_per_rad, double e, double lambda) {
  const double c0 = a0_per_rad / 57.3;  // c_ya0^alpha per degree as the paper writes it
  return c0 / (1.0 + 57.3 * c0 / (e * kPi * lambda)) * 57.3;
}

TEST(AeroSurface, LiftSlopeMatchesEq27) {
  // Reference: paper 000 eq. 27 (exact in the attached range by construction, tol 1e-9).
  for (double a0 : {0.0, deg2rad(-2.1)}) {
    const auto p = wing(8, a0);
    const double h = deg2rad(0.5);
    const double slope = (lift_coefficient(p, deg2rad(3) + h) - lift_coefficient(p, deg2rad(3) - h)) / (2 * h);
    const double cl3 = lift_coefficient(p, deg2rad(3));
    const double expected = eq27_slope_per_rad(kA0, 0.85, 6.0);
    EXPECT_NEAR(slope, expected, 1e-8 * expected);
    EXPECT_NEAR(cl3, expected * (deg2rad(3) - a0), 1e-9);
  }
}

TEST(AeroSurface, InducedDragIsCl2OverEPiLambda) {
  // Reference: eq. 30 c_xai = c_ya^2/(e pi lambda) plus eq. 31 profile drag, tol 1e-9.
  const auto p = wing();
  const double alpha = deg2rad(4.0), V = 50.0, q = 0.5 * 1.225 * V * V;
  const auto r = surface_loads(p, flow(V, alpha), {});
  const Vec3 drag_dir(-std::cos(alpha), std::sin(alpha), 0.0);
  const double cd = r.loads.force_b.dot(drag_dir) / (q * p.area);
  const double cl = r.lift_coefficient;
  EXPECT_NEAR(cd - (p.cxa0 + p.k_profile * cl * cl), cl * cl / (0.85 * kPi * 6.0), 1e-9);
}

TEST(AeroSurface, SymmetryInSideslipAndAileron) {
  const auto p = wing();
  const auto a = surface_loads(p, flow(60, deg2rad(5), deg2rad(8)), {});
  const auto b = surface_loads(p, flow(60, deg2rad(5), deg2rad(-8)), {});
  EXPECT_NEAR(a.loads.force_b.y(), b.loads.force_b.y(), 1e-9 * std::abs(a.loads.force_b.y()));
  EXPECT_NEAR(a.loads.moment_b.x(), -b.loads.moment_b.x(), 1e-6);
  const auto c = surface_loads(p, flow(60, deg2rad(5)), {});
  EXPECT_NEAR(c.loads.moment_b.x(), 0.0, 1e-9);
  EXPECT_NEAR(c.loads.moment_b.y(), 0.0, 1e-9);
  EXPECT_NEAR(c.loads.force_b.z(), 0.0, 1e-9);
  // Positive aileron (right aileron down): negative rolling moment (GOST), lift unchanged.
  const double d = deg2rad(10);
  SurfaceFlow f;
  f.deflections = &d;
  f.deflection_count = 1;
  const auto e = surface_loads(p, flow(60, deg2rad(5)), f);
  EXPECT_LT(e.loads.moment_b.x(), -100.0);
  EXPECT_NEAR(e.lift_coefficient, c.lift_coefficient, 1e-12);
}

TEST(AeroSurface, RollDampingMatchesStripTheory) {
  // Reference: strip theory of a rectangular wing, C_lp = -a_w / 6 per p b/(2V), with a_w the
  // finite-wing slope (each strip carries it); with N strips the midpoint sum gives
  // (1 - 1/N^2) of the integral. Tolerance 1 %. Sign: a positive roll rate is opposed.
  const int N = 16;
  const auto p = wing(N);
  const double V = 60.0, q = 0.5 * 1.225 * V * V, rate = 0.05;  // [rad/s]
  auto k = flow(V, deg2rad(2));
  k.omega_b = Vec3(rate, 0, 0);
  const auto r = surface_loads(p, k, {});
  const double clp = r.loads.moment_b.x() / (q * p.area * p.span) / (rate * p.span / (2 * V));
  const double aw = finite_wing_lift_slope(kA0, 0.85, 6.0);
  EXPECT_LT(r.loads.moment_b.x(), 0.0);
  EXPECT_NEAR(clp, -aw / 6.0 * (1.0 - 1.0 / (N * N)), 0.01 * aw / 6.0);
}

TEST(AeroSurface, TailPitchDampingAndElevatorSign) {
  LiftingSurfaceParams t;
  t.name = "htail";
  t.airfoil = make_linear_airfoil(6.2, 0.0, deg2rad(15.0), 0.006, 0.0);
  t.area = 3.0;
  t.span = 3.5;
  t.aspect_ratio = t.span * t.span / t.area;
  t.oswald = 0.8;
  t.position_b = Vec3(-5.0, 0.8, 0.0);
  t.strips = 4;
  ControlSurfaceParams el;
  el.name = "elevator";
  el.chord_ratio = 0.3;
  el.max_deflection = deg2rad(25);
  t.controls.push_back(el);
  t.finalize();
  auto k = flow(60, 0.0);
  k.omega_b = Vec3(0, 0, 0.1);  // nose-up pitch rate
  EXPECT_LT(surface_loads(t, k, {}).loads.moment_b.z(), 0.0);
  const double d = deg2rad(5);
  SurfaceFlow f;
  f.deflections = &d;
  f.deflection_count = 1;
  const auto r = surface_loads(t, flow(60, 0.0), f);
  EXPECT_LT(r.loads.moment_b.z(), 0.0);  // positive elevator (trailing edge down): nose down
  EXPECT_GT(r.loads.force_b.y(), 0.0);
  // Thin-airfoil flap theory (Glauert): tau(0.5) = 1 - (pi/2 - 1)/pi, tau(1) = 1, tau(0) = 0.
  EXPECT_NEAR(flap_effectiveness(0.5), 1.0 - (kPi / 2 - 1) / kPi, 1e-12);
  EXPECT_NEAR(flap_effectiveness(1.0), 1.0, 1e-12);
  EXPECT_NEAR(flap_effectiveness(0.0), 0.0, 1e-12);
}

TEST(AeroSurface, FinSideForceYawDampingRudder) {
  LiftingSurfaceParams fin;
  fin.name = "fin";
  fin.airfoil = make_linear_airfoil(6.2, 0.0, deg2rad(15.0), 0.006, 0.0);
  fin.area = 2.5;
  fin.span = 1.8;
  fin.aspect_ratio = 1.55 * fin.span * fin.span / fin.area;
  fin.oswald = 0.8;
  fin.dihedral = deg2rad(-90);
  fin.symmetric = false;
  fin.strips = 4;
  fin.position_b = Vec3(-5.2, 0.6, 0.0);
  ControlSurfaceParams rud;
  rud.name = "rudder";
  rud.chord_ratio = 0.3;
  rud.max_deflection = deg2rad(25);
  fin.controls.push_back(rud);
  fin.finalize();
  const auto b = surface_loads(fin, flow(60, 0.0, deg2rad(5)), {});
  EXPECT_LT(b.loads.force_b.z(), 0.0);   // beta > 0: force to the left
  EXPECT_LT(b.loads.moment_b.y(), 0.0);  // weathercock: nose turns right (into the wind)
  EXPECT_LT(b.loads.moment_b.x(), 0.0);  // fin above the CG: rolls left (dihedral effect)
  auto k = flow(60, 0.0);
  k.omega_b = Vec3(0, 0.1, 0);  // nose-left yaw rate
  EXPECT_GT(surface_loads(fin, k, {}).loads.moment_b.y() * -1.0, 0.0);
  const double d = deg2rad(5);
  SurfaceFlow f;
  f.deflections = &d;
  f.deflection_count = 1;
  EXPECT_LT(surface_loads(fin, flow(60, 0.0), f).loads.moment_b.y(), 0.0);  // GOST: +rudder -> m_y < 0
}

TEST(AeroSurface, StallFromSectionAndPostStallBlend) {
  auto p = wing(8);
  // First angle where the lift-curve slope falls below half the attached slope.
  double amax = 0;
  const double step = deg2rad(0.25), attached = finite_wing_lift_slope(kA0, 0.85, 6.0);
  for (double a = 0; a < 30; a += 0.25) {
    const double s = (lift_coefficient(p, deg2rad(a) + step) - lift_coefficient(p, deg2rad(a))) / step;
    if (s < 0.5 * attached) {
      amax = a;
      break;
    }
  }
  // The linear section stalls at 15 deg (cl = 6 * 0.262 = 1.571); the finite wing reaches it
  // at 15 deg + alpha_i = 15 + 1.571/(0.85 pi 6) rad = 20.6 deg (to the 0.25 deg grid).
  EXPECT_NEAR(amax, 15.0 + rad2deg(1.571 / (0.85 * kPi * 6.0)), 0.3);
  p.cd90 = 1.2;
  p.post_stall_start = deg2rad(18);
  p.post_stall_width = deg2rad(12);
  p.finalize();  // derived data (the strip table) follow the changed parameters
  // Flow from above at 90 deg: flat plate, no lift, drag cd90.
  AirframeKinematics k;
  k.v_air_b = Vec3(0, 10, 0);
  const auto r = surface_loads(p, k, {});
  const double q = 0.5 * 1.225 * 100;
  EXPECT_NEAR(r.loads.force_b.x(), 0.0, 1e-6);
  EXPECT_NEAR(-r.loads.force_b.y() / (q * p.area), 1.2 + 0.0, 1e-6);
}

TEST(AeroSurface, RotorWashSeenByStripsUnderTheRotor) {
  auto p = wing(16);
  RotorWash w[2];
  for (int i = 0; i < 2; ++i) {
    w[i].hub_b = Vec3(0.0, 1.0, (i == 0 ? -1 : 1) * 4.5);
    w[i].direction_b = -Vec3::UnitY();
    w[i].radius = 2.5;
    w[i].velocity_b = Vec3(0, -12.0, 0);
  }
  SurfaceFlow f;
  f.washes = w;
  f.wash_count = 2;
  const auto r = surface_loads(p, flow(1e-3, 0.0), f);
  EXPECT_NEAR(r.wash_fraction, 2.5 / 4.5, 0.07);  // tip to 2.0 m of the 4.5 m semispan
  EXPECT_LT(r.loads.force_b.y(), 0.0);            // download
  EXPECT_NEAR(r.loads.moment_b.x(), 0.0, 1e-6);   // symmetric
  // Airplane mode: the wash goes aft over the wing and raises its dynamic pressure.
  for (auto& x : w) x.direction_b = -Vec3::UnitX(), x.hub_b = Vec3(3.0, 0.0, x.hub_b.z()), x.velocity_b = Vec3(-10, 0, 0);
  const auto base = surface_loads(p, flow(60, deg2rad(3)), {});
  const auto washed = surface_loads(p, flow(60, deg2rad(3)), f);
  EXPECT_GT(washed.loads.force_b.y(), base.loads.force_b.y());
}

using test::Uniform;

// Two random rotor wakes beside a wing (hub, direction, radius, wash velocity), with a disk normal
// (skewed wake) when `skewed`.
void random_washes(Uniform& uni, RotorWash (&w)[2], bool skewed) {
  for (int i = 0; i < 2; ++i) {
    w[i].hub_b = Vec3(uni(-1, 3), uni(0, 2), (i == 0 ? -1 : 1) * uni(3, 5));
    w[i].direction_b = Vec3(uni(-1, 0), uni(-1, 0.2), uni(-0.2, 0.2)).normalized();
    w[i].radius = uni(1.5, 3.5);
    w[i].velocity_b = Vec3(uni(-15, 0), uni(-15, 0), uni(-1, 1));
    if (skewed) w[i].disk_normal_b = Vec3(uni(-1, 0), uni(-1, 0), 0.0).normalized();
  }
}

// The strip kernels of surface_loads() (two lanes, baseline; four lanes, AVX2, also at the AVX-512
// level, when the CPU has it: every level is run here) repeat the scalar form's operations lane by lane: bit-identical results
// (reference: surface_loads_scalar) over random flows (angles past +-180 deg included), body rates,
// rotor washes (skewed, plain and absent), control deflections, odd and even strip counts, partial
// vectors, one-sided surfaces.
TEST(AeroSurface, VectorisedStripsEqualTheScalarForm) {
  Uniform uni{12345};
  std::vector<SimdLevel> levels{SimdLevel::baseline};
  if (simd_level_available(SimdLevel::avx2)) levels.push_back(SimdLevel::avx2);
  if (simd_level_available(SimdLevel::avx512)) levels.push_back(SimdLevel::avx512);
  for (int strips : {1, 3, 4, 5, 7, 12, 32}) {
    LiftingSurfaceParams p = wing(strips % 2 ? strips + 1 : strips);
    if (strips % 2) {  // one-sided (fin-like) surface with an odd strip count
      p.symmetric = false;
      p.strips = strips;
      p.dihedral = deg2rad(-90.0);
      p.finalize();
    }
    for (int trial = 0; trial < 300; ++trial) {
      AirframeKinematics k = flow(uni(0.0, 80.0), uni(-kPi, kPi), uni(-0.5, 0.5));
      k.omega_b = Vec3(uni(-1, 1), uni(-1, 1), uni(-1, 1));
      k.cg_b = Vec3(uni(-0.3, 0.3), uni(-0.3, 0.3), 0.0);
      RotorWash w[2];
      random_washes(uni, w, trial % 3 != 0);
      const double defl[3] = {uni(-0.6, 0.6), uni(-0.6, 0.6), uni(-0.6, 0.6)};
      SurfaceFlow f;
      f.washes = trial % 4 == 0 ? nullptr : w;
      f.wash_count = trial % 4 == 0 ? 0 : 2;
      f.deflections = defl;
      f.deflection_count = 3;
      f.alpha_shift = uni(-0.1, 0.1);
      f.alpha_shift = trial % 10 == 0 ? uni(-4.0, 4.0) : uni(-0.1, 0.1);
      const SurfaceResult b = surface_loads_scalar(p, k, f);
      for (SimdLevel level : levels) {
        const SurfaceResult a = surface_loads(p, k, f, level);
        ASSERT_TRUE(a.loads.force_b == b.loads.force_b && a.loads.moment_b == b.loads.moment_b)
            << "strips " << strips << " trial " << trial << " " << to_string(level);
        ASSERT_EQ(a.lift_coefficient, b.lift_coefficient);
        ASSERT_EQ(a.max_alpha_eff, b.max_alpha_eff);
        ASSERT_EQ(a.lift, b.lift);
        ASSERT_EQ(a.wash_fraction, b.wash_fraction);
      }
    }
  }
}

// Several surfaces in one kernel call give each surface's own evaluation bit for bit (reference:
// surface_loads one surface at a time): one to six surfaces (beyond the kernel's four the rest go
// one by one), each with its own flow, washes on some, strip counts 1..12.
TEST(AeroSurface, SurfacesInOneCallEqualOneAtATime) {
  Uniform uni{777};
  std::vector<LiftingSurfaceParams> ps;
  for (int strips : {12, 4, 3, 3, 5, 1}) {
    LiftingSurfaceParams p = wing(strips % 2 ? strips + 1 : strips);
    if (strips % 2) {
      p.symmetric = false;
      p.strips = strips;
      p.dihedral = deg2rad(-90.0);
      p.position_b = Vec3(-5.0, 0.4, uni(-2, 2));
      p.finalize();
    }
    ps.push_back(p);
  }
  for (int trial = 0; trial < 200; ++trial) {
    AirframeKinematics k = flow(uni(0.0, 80.0), uni(-kPi, kPi), uni(-0.5, 0.5));
    k.omega_b = Vec3(uni(-1, 1), uni(-1, 1), uni(-1, 1));
    RotorWash w[2];
    random_washes(uni, w, false);
    const double defl[3] = {uni(-0.6, 0.6), uni(-0.6, 0.6), uni(-0.6, 0.6)};
    SurfaceFlow fl[6];
    const LiftingSurfaceParams* pp[6];
    const SurfaceFlow* fp[6];
    for (int s = 0; s < 6; ++s) {
      fl[s].deflections = defl;
      fl[s].deflection_count = 3;
      fl[s].alpha_shift = uni(-0.1, 0.1);
      if (s % 2 == 0) fl[s].washes = w, fl[s].wash_count = 2;
      pp[s] = &ps[static_cast<std::size_t>(s)];
      fp[s] = &fl[s];
    }
    const int count = 1 + trial % 6;
    SurfaceResult many[6];
    surface_loads(pp, fp, count, k, many);
    for (int s = 0; s < count; ++s) {
      const SurfaceResult one = surface_loads(*pp[s], k, *fp[s]);
      ASSERT_TRUE(many[s].loads.force_b == one.loads.force_b && many[s].loads.moment_b == one.loads.moment_b)
          << "count " << count << " surface " << s << " trial " << trial;
      ASSERT_EQ(many[s].lift_coefficient, one.lift_coefficient);
      ASSERT_EQ(many[s].max_alpha_eff, one.max_alpha_eff);
      ASSERT_EQ(many[s].wash_fraction, one.wash_fraction);
    }
  }
}

TEST(AeroInterference, DatcomDownwashAndSidewash) {
  DownwashGeometry g;
  g.aspect_ratio = 6;
  g.span = 9;
  g.tail_arm = 5;
  g.tail_height = 1.0;
  const double de = datcom_downwash_gradient(g);
  // Far-field lifting-line value 2 a_w/(pi A) = 0.46 for a_w = 4.37; a near tail sees less.
  EXPECT_GT(de, 0.25);
  EXPECT_LT(de, 0.5);
  g.tail_arm = 10;
  EXPECT_LT(datcom_downwash_gradient(g), de);
  SidewashGeometry s;
  s.fin_area = 2.5;
  s.wing_area = 13;
  s.body_depth = 1.6;
  s.z_wing = -0.6;  // high wing
  const double sw = datcom_sidewash_factor(s);
  EXPECT_NEAR(sw, 0.724 + 3.06 * 2.5 / 13 / 2 + 0.4 * (-0.6) / 1.6 + 0.009 * 6, 1e-12);
}

// Tabulated strip solution (the default, LiftingSurfaceParams::strip_table_step = 0.1 deg) against
// the exact induced-angle solve (solve_strip, iterated to 1e-12 rad) at 36001 angles over
// -180..180 deg that are off the table grid. Reference: the exact solve. Tolerances: in the
// attached range the solution is linear in alpha, so the interpolation is exact to round-off
// (1e-9); elsewhere the error is confined to cells holding a section-table breakpoint or the
// post-stall blend: |d c_ya|, |d c_d|, |d c_m| <= 3e-3 (measured 2.7e-3 at the NACA 2412 negative
// stall, 1.9e-3 NACA 0012, 1.0e-3 for the blend; the section data's own uncertainty is +-3 % in
// the attached range, +-20 % past stall), |d alpha_i| <= 2e-4 rad.
TEST(AeroSurface, TabulatedStripSolutionMatchesExactSolve) {
  const std::filesystem::path dir = std::filesystem::path(FDYN_SOURCE_DIR) / "data/airfoils";
  struct Case {
    const char* name;
    AirfoilPtr airfoil;
    double cd90;
  } cases[] = {{"naca2412 table", load_airfoil(dir / "naca2412.yaml"), 0.0},
               {"naca0012 table", load_airfoil(dir / "naca0012.yaml"), 0.0},
               {"linear + post-stall blend", make_linear_airfoil(kA0, deg2rad(-2.0), deg2rad(15.0), 0.006, 0.004), 1.25}};
  for (const Case& c : cases) {
    LiftingSurfaceParams p = wing();
    p.airfoil = c.airfoil;
    if (c.cd90 > 0.0) {
      p.cd90 = c.cd90;
      p.post_stall_start = deg2rad(30.0);
      p.post_stall_width = deg2rad(25.0);
    }
    p.finalize();
    ASSERT_FALSE(p.strip_table.empty());
    double worst_c = 0.0, worst_ai = 0.0, worst_attached = 0.0;
    for (int k = 0; k <= 36000; ++k) {
      const double alpha = deg2rad(-180.0 + 0.01 * k + 0.0037);
      if (alpha > kPi) break;
      const StripSolution e = solve_strip(p, alpha), t = p.strip_table(alpha);
      const double dc = std::max({std::abs(e.cl - t.cl), std::abs(e.cd_section - t.cd_section), std::abs(e.cm - t.cm)});
      worst_c = std::max(worst_c, dc);
      worst_ai = std::max(worst_ai, std::abs(e.alpha_i - t.alpha_i));
      if (std::abs(alpha) < deg2rad(6.0)) worst_attached = std::max(worst_attached, std::abs(e.cl - t.cl));
    }
    EXPECT_LE(worst_c, 3e-3) << c.name;
    EXPECT_LE(worst_ai, 2e-4) << c.name;
    if (c.cd90 > 0.0) {
      EXPECT_LE(worst_attached, 1e-9) << c.name;  // linear section: exact
    }
  }
}

// The whole surface with the table and with the exact solve: lift coefficient within the table
// tolerance above at attached and stalled angles (same reference and reasoning).
TEST(AeroSurface, TabulatedSurfaceLoadsMatchExactSolve) {
  LiftingSurfaceParams exact = wing();
  exact.strip_table_step = 0.0;
  exact.finalize();
  const LiftingSurfaceParams tab = wing();
  EXPECT_TRUE(exact.strip_table.empty());
  for (double a_deg : {-90.0, -30.0, -5.0, 0.0, 3.0, 10.0, 14.0, 20.0, 45.0, 120.0}) {
    const double a = deg2rad(a_deg);
    EXPECT_NEAR(lift_coefficient(tab, a), lift_coefficient(exact, a), 2e-3) << a_deg;
  }
  EXPECT_NEAR(lift_coefficient(tab, deg2rad(3.0)), lift_coefficient(exact, deg2rad(3.0)), 1e-9);
}

}  // namespace
}  // namespace fdyn
