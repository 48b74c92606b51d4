//! Rotor model set-up, file loading, state packing, mounting transforms.
#include "fdyn/build_info.hpp"
#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "fdyn/io/errors.hpp"
#include "fdyn/math/fast_trig.hpp"
#include "fdyn/math/simd_lanes.hpp"
#include "fdyn/rotor/rotor.hpp"
#include "fdyn/rotor/section_lookup.hpp"
#include "../support/test_util.hpp"

using namespace fdyn;

namespace {
const std::string kData = std::string(FDYN_SOURCE_DIR) + "/data/";
std::filesystem::path write_tmp(const std::string& name, const std::string& text) {
  static const test::TempDir dir;  // this process's own folder (tests run in parallel processes)
  return dir.write(name, text);
}
}  // namespace

TEST(RotorUnit, ShippedRotorDerivedQuantities) {
  const RotorModel m = RotorModel::load(kData + "rotors/paper000_rotor.yaml");
  EXPECT_NEAR(m.solidity(), 0.1146, 1e-9);                            // paper table
  EXPECT_NEAR(m.params().chord(0.5), 0.1146 * kPi * 2.5 / 3, 1e-12);  // c = sigma pi R / N
  // Uniform 3.8 kg/m from e = 0.1 m to R = 2.5 m: closed-form integrals.
  const double L = 2.4, mpl = 3.8;
  EXPECT_NEAR(m.inertia().mass, mpl * L, 1e-9);
  EXPECT_NEAR(m.inertia().i_beta, mpl * L * L * L / 3, 1e-9);
  EXPECT_NEAR(m.inertia().s_beta, mpl * L * L / 2, 1e-9);
  EXPECT_NEAR(m.inertia().i_beta_a, mpl * (L * L * L / 3 + 0.1 * L * L / 2), 1e-9);
  EXPECT_NEAR(m.inertia().nu2, 1 + 1.5 * 0.04 / 0.96, 1e-9);
  EXPECT_GT(m.inertia().lock_number, 4.0);
  EXPECT_LT(m.inertia().lock_number, 6.0);
  EXPECT_EQ(m.params().sense, 1);
}

TEST(RotorUnit, PackUnpackAndNames) {
  RotorModel m = RotorModel::load(kData + "rotors/paper000_rotor.yaml");
  RotorOptions o = m.params().options;
  o.inflow = InflowModel::pitt_peters;
  m = m.with_options(o);
  EXPECT_EQ(m.state_size(), 9);
  RotorState s;
  for (int i = 0; i < 3; ++i) { s.beta[i] = 0.1 * i; s.beta_dot[i] = 1.0 + i; s.inflow[i] = 0.01 * (i + 1); }
  double x[9];
  m.pack(s, x);
  RotorState t;
  m.unpack(x, t);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(t.beta[i], s.beta[i]);
    EXPECT_EQ(t.beta_dot[i], s.beta_dot[i]);
    EXPECT_EQ(t.inflow[i], s.inflow[i]);
  }
  EXPECT_EQ(m.state_name(0), "beta_0");
  EXPECT_EQ(m.state_name(3), "beta_dot_0");
  EXPECT_EQ(m.state_name(8), "lambda_1c");
}

// Reference: Eigen's angle-axis rotation (Rodrigues' formula) by tilt - tilt_ref, applied to the
// shaft axes at tilt_ref; the pose from the angles' cosines and sines must agree to 1e-15 per
// element (round-off of the angle difference) for any axis, tilt and reference.
TEST(RotorUnit, MountingPoseIsTheRotationAboutTheTiltAxis) {
  RotorMounting mt;
  mt.pivot_b = Vec3(0.3, 1.0, -4.5);
  mt.hub_from_pivot_s = Vec3(0.1, 1.2, -0.05);
  mt.C_b_s0 = Eigen::AngleAxisd(0.2, Vec3(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  for (int i = 0; i < 50; ++i) {
    mt.tilt_axis_b = Vec3(std::sin(0.7 * i), std::cos(1.3 * i), 0.5 + 0.01 * i).normalized();
    mt.tilt_ref = -3.0 + 0.12 * i;
    const double tilt = 2.0 - 0.09 * i;
    const Mat3 C_ref = Eigen::AngleAxisd(tilt - mt.tilt_ref, mt.tilt_axis_b).toRotationMatrix() * mt.C_b_s0;
    const MountingPose p = mounting_pose(mt, tilt);
    EXPECT_LT((p.C_bs - C_ref).cwiseAbs().maxCoeff(), 1e-15) << i;
    EXPECT_LT((p.hub_b - (mt.pivot_b + C_ref * mt.hub_from_pivot_s)).cwiseAbs().maxCoeff(), 1e-14) << i;
    const MountingPose q =
        mounting_pose(mt, std::cos(tilt), std::sin(tilt), std::cos(mt.tilt_ref), std::sin(mt.tilt_ref));
    EXPECT_EQ(q.C_bs, p.C_bs);
    EXPECT_EQ(q.hub_b, p.hub_b);
  }
}

TEST(RotorUnit, MountingTiltConvention) {
  RotorMounting mt;
  mt.pivot_b = Vec3(0.0, 1.0, -4.5);  // left wing tip
  mt.hub_from_pivot_s = Vec3(0.0, 1.0, 0.0);
  const MountingPose heli = mounting_pose(mt, deg2rad(90.0));
  EXPECT_TRUE(heli.C_bs.isApprox(Mat3::Identity(), 1e-12));
  EXPECT_TRUE(heli.hub_b.isApprox(Vec3(0.0, 2.0, -4.5), 1e-12));
  const MountingPose plane = mounting_pose(mt, 0.0);
  EXPECT_TRUE((plane.C_bs * Vec3::UnitY()).isApprox(Vec3::UnitX(), 1e-12));  // shaft forward
  EXPECT_TRUE(plane.hub_b.isApprox(Vec3(1.0, 1.0, -4.5), 1e-12));
  RotorLoads L;
  L.force_s = Vec3(0.0, 1000.0, 0.0);
  L.moment_s = Vec3(0.0, -200.0, 0.0);
  Vec3 F, M;
  loads_to_body(heli, L, F, M);
  EXPECT_TRUE(F.isApprox(Vec3(0.0, 1000.0, 0.0)));
  // Thrust at z = -4.5 (left tip): roll moment r x F = (-4.5 * ...): M_x = y F_z - z F_y = +4500.
  EXPECT_NEAR(M.x(), 4500.0, 1e-9);
  EXPECT_NEAR(M.y(), -200.0, 1e-9);
  // Roll rate moves the hub: v = w x r.
  RotorInput in;
  hub_kinematics(mt, heli, Vec3(10.0, 0.0, 0.0), Vec3(1.0, 0.0, 0.0), Vec3::Zero(), Vec3(0, kStandardGravity, 0), 0.0, 0.0, in);
  EXPECT_TRUE(in.v_air_s.isApprox(Vec3(10.0, 4.5, 2.0), 1e-12));
}

TEST(RotorUnit, StoppedRotorGivesZeroLoads) {
  const RotorModel m = RotorModel::load(kData + "rotors/paper000_rotor.yaml");
  RotorInput in;
  in.omega = 0.0;
  RotorState x, d;
  RotorLoads L;
  m.evaluate(x, in, d, L);
  EXPECT_EQ(L.force_s.norm(), 0.0);
}

TEST(RotorBadInput, RejectsInconsistentGeometry) {
  const std::string base = "name: t\nblades: 3\nradius: 2.5\nchord: 0.3\ntwist: {x: [0, 1], y: [0, 0]}\n"
                           "mass_per_length: 4\nrotor_speed: 80\nairfoil: " + kData + "airfoils/paper_linear.yaml\n";
  EXPECT_NO_THROW(RotorModel::load(write_tmp("rotor_ok.yaml", base)));
  EXPECT_THROW(RotorModel::load(write_tmp("rotor_b1.yaml", base + "hinge_offset: 0.5\nroot_cutout: 0.2\n")), InputError);
  EXPECT_THROW(RotorModel::load(write_tmp("rotor_b2.yaml", base + "radiuss: 3\n")), InputError);
  EXPECT_THROW(RotorModel::load(write_tmp("rotor_b3.yaml", base + "sense: left\n")), InputError);
  EXPECT_THROW(RotorModel::load(write_tmp("rotor_b4.yaml", base + "model: {inflow: glauert}\n")), InputError);
  EXPECT_THROW(RotorModel::load(write_tmp("rotor_b5.yaml", base + "model: {n_radial: 100}\n")), InputError);
}

// ---- inner-loop helpers (section_lookup.hpp) --------------------------------------------------
// Reference: libm's std::atan2 (correctly rounded to < 1 ulp). atan2_fast must agree to 1e-15 rad over
// all quadrants and a wide magnitude range (measured: 4.4e-16), including the axes.
TEST(RotorUnit, FastAtan2MatchesLibm) {
  std::mt19937_64 g(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double y = u(g) * std::pow(10.0, 3.0 * u(g)), x = u(g) * std::pow(10.0, 3.0 * u(g));
    worst = std::max(worst, std::abs(rotor_detail::atan2_fast(y, x) - std::atan2(y, x)));
  }
  EXPECT_LE(worst, 1e-15);
  for (double y : {-2.0, -0.0, 0.0, 3.0})
    for (double x : {-5.0, 0.0, 1.0}) {
      if (x == 0.0 && y == 0.0) continue;
      if (y == 0.0 && x < 0.0) continue;  // +-pi branch cut: either sign is acceptable
      EXPECT_NEAR(rotor_detail::atan2_fast(y, x), std::atan2(y, x), 1e-15) << y << " " << x;
    }
  EXPECT_EQ(rotor_detail::atan2_fast(0.0, 0.0), 0.0);
  // Non-finite input (a diverged state inside an integrator stage) gives NaN, never an index
  // outside the eighths table (the lane forms: LaneAtan2IsBitIdenticalToScalar).
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(std::isnan(rotor_detail::atan2_fast(nan, 1.0)));
  EXPECT_TRUE(std::isnan(rotor_detail::atan2_fast(inf, inf)));
}

// Reference: libm's std::sin/std::cos (within 1 ulp). sincos_small (the blade flap angle's sine and
// cosine) must agree to 2 ulp over its series range |a| <= 1/4 and equal them exactly outside.
TEST(RotorUnit, SmallAngleSinCosMatchesLibm) {
  std::mt19937_64 g(3);
  std::uniform_real_distribution<double> u(-0.25, 0.25);
  double worst_s = 0.0, worst_c = 0.0;  // [ulp]
  for (int i = 0; i < 200000; ++i) {
    const double a = i < 1000 ? u(g) * 1e-6 : u(g);
    double s, c;
    sincos_small(a, s, c);
    const double rs = std::sin(a), rc = std::cos(a);
    if (rs != 0.0) worst_s = std::max(worst_s, std::abs(s - rs) / (std::nextafter(std::abs(rs), 1.0) - std::abs(rs)));
    worst_c = std::max(worst_c, std::abs(c - rc) / (std::nextafter(rc, 2.0) - rc));
  }
  EXPECT_LE(worst_s, 2.0);
  EXPECT_LE(worst_c, 2.0);
  for (double a : {0.2500001, -0.3, 1.0, -2.5, 100.0}) {
    double s, c;
    sincos_small(a, s, c);
    EXPECT_EQ(s, std::sin(a)) << a;
    EXPECT_EQ(c, std::cos(a)) << a;
  }
  double s, c;
  sincos_small(0.0, s, c);
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(c, 1.0);
  sincos_small(std::numeric_limits<double>::quiet_NaN(), s, c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
}

// The lane form of the element kernels (math/simd_lanes.hpp; two lanes here, the four-lane AVX2
// copy through its kernel in RotorKernels.*) repeats the scalar atan2_fast lane by lane:
// bit-identical to it (reference: the scalar function, itself checked against libm above), NaN for
// a non-finite lane.
template <int N>
void expect_lane_atan2_is_scalar(std::mt19937_64& g) {
  using vd = typename simd_lanes::V<N>::d;
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 50000; ++i) {
    vd y, x;
    for (int l = 0; l < N; ++l) {
      y[l] = (i + l) % 7 == 0 ? 0.0 : u(g) * std::pow(10.0, 3.0 * u(g));
      x[l] = (i + l) % 5 == 0 ? 0.0 : u(g) * std::pow(10.0, 3.0 * u(g));
    }
    const vd a = simd_lanes::atan2_fast<N>(y, x);
    for (int l = 0; l < N; ++l) ASSERT_EQ(a[l], atan2_fast(y[l], x[l])) << N << " lanes: " << y[l] << " " << x[l];
  }
  vd y, x;
  for (int l = 0; l < N; ++l) {
    y[l] = l % 2 ? std::numeric_limits<double>::infinity() : std::numeric_limits<double>::quiet_NaN();
    x[l] = l % 2 ? -std::numeric_limits<double>::infinity() : 1.0;
  }
  const vd a = simd_lanes::atan2_fast<N>(y, x);
  for (int l = 0; l < N; ++l) EXPECT_TRUE(std::isnan(a[l])) << N << " lanes, lane " << l;
}

TEST(RotorUnit, LaneAtan2IsBitIdenticalToScalar) {
  std::mt19937_64 g(11);
  expect_lane_atan2_is_scalar<2>(g);
}

// The kernels read a table node's consecutive entries as one row per lane (gather_rows4, the
// transposed rows): the same values as indexing the table entry by entry (reference: plain
// indexing), for the two-lane form and the generic one, at the first and last rows of the table.
template <int N>
void expect_rows_are_indexed_entries() {
  using vd = typename simd_lanes::V<N>::d;
  double table[40];
  for (int i = 0; i < 40; ++i) table[i] = 0.5 * i - 3.25 + 1e-3 * i * i;
  for (int start = 0; start + N <= 37; ++start) {
    int base[N];
    for (int l = 0; l < N; ++l) base[l] = (start * 7 + 11 * l) % 37;  // any rows, up to the last full one
    vd out[4];
    simd_lanes::gather_rows4<N>(table, base, out);
    for (int f = 0; f < 4; ++f)
      for (int l = 0; l < N; ++l) ASSERT_EQ(out[f][l], table[base[l] + f]) << N << " lanes, row " << base[l];
  }
}

TEST(RotorUnit, LaneRowsAreTheTableEntries) {
  expect_rows_are_indexed_entries<2>();
  expect_rows_are_indexed_entries<8>();
}

// Huge blade angles occur (the small-angle theory's UP/UT near reverse flow; a diverged flap state
// through the pitch-flap coupling). Wrapping them by repeated 2 pi steps would take forever: beyond
// kWrapLimit they are reduced by the exact remainder (reference: fmod of the same double 2 pi, to the
// rounding of 2 pi times the number of turns), inf and NaN give NaN;
// within the limit the wrap is the repeated 2 pi step written out.
TEST(RotorUnit, SectionLookupWrapsHugeAnglesAtOnce) {
  using rotor_detail::wrap_pi;
  EXPECT_EQ(wrap_pi(15.0), (15.0 - 2.0 * kPi) - 2.0 * kPi);
  EXPECT_EQ(wrap_pi(-3.5), -3.5 + 2.0 * kPi);
  for (double a : {1e300, -1e300, 1e9, -1e9, 65.0 * kPi, 1e17}) {
    const double w = wrap_pi(a);
    EXPECT_TRUE(w >= -kPi && w < kPi) << a;
    double ref = std::fmod(a, 2.0 * kPi);
    if (ref >= kPi) ref -= 2.0 * kPi;
    if (ref < -kPi) ref += 2.0 * kPi;
    EXPECT_NEAR(std::remainder(w - ref, 2.0 * kPi), 0.0, 1e-9) << a;
  }
  for (double a : {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                   std::numeric_limits<double>::quiet_NaN()})
    EXPECT_TRUE(std::isnan(wrap_pi(a))) << a;
  const AirfoilPtr af = load_airfoil(kData + "airfoils/naca23012.yaml");
  rotor_detail::SectionLookup lk;
  lk.build(*af);
  double cl = 0.0, cd = 0.0, c1, d1;
  lk.eval(*af, std::numeric_limits<double>::infinity(), 0.0, cl, cd);
  EXPECT_TRUE(std::isnan(cl) && std::isnan(cd));
  lk.eval(*af, 1e12, 0.0, c1, d1);  // the element kernels' lane form: RotorKernels.HugeAndNonFiniteAngles
  EXPECT_TRUE(std::isfinite(c1) && std::isfinite(d1));
}

// Reference: the airfoil's own Airfoil::coefficients(). The inlined uniform-grid lookup must return the
// same cl, cd (to 1e-12) for any alpha (wrapped), for a table on whole degrees (all cells on the grid),
// for the linear model with a curved drag polar (most cells fall back), and for a Mach-dependent table
// (lookup inactive, fallback at the given Mach number).
TEST(RotorUnit, SectionLookupReproducesAirfoil) {
  const std::string mach_file = write_tmp("af_mach.yaml",
      "model: table\nmach_tables:\n"
      "  - {mach: 0.2, rows: [[-180, 0, 0.02], [-90, 0, 2.0], [-10, -1.0, 0.012], [10, 1.0, 0.012], [90, 0, 2.0], [180, 0, 0.02]]}\n"
      "  - {mach: 0.8, rows: [[-180, 0, 0.03], [-90, 0, 2.0], [-10, -1.2, 0.03], [10, 1.2, 0.03], [90, 0, 2.0], [180, 0, 0.03]]}\n").string();
  struct Case {
    std::string file;
    bool active;
    double min_exact;
  };
  for (const Case& c : {Case{kData + "airfoils/naca23012.yaml", true, 1.0}, Case{kData + "airfoils/naca0012.yaml", true, 1.0},
                        Case{kData + "airfoils/paper_linear.yaml", true, 0.0}, Case{mach_file, false, 0.0}}) {
    const AirfoilPtr af = load_airfoil(c.file);
    rotor_detail::SectionLookup lk;
    lk.build(*af);
    EXPECT_EQ(lk.active(), c.active) << c.file;
    EXPECT_GE(lk.exact_fraction(), c.min_exact) << c.file;
    std::mt19937_64 g(3);
    std::uniform_real_distribution<double> u(-3.0 * kPi, 3.0 * kPi), um(0.0, 1.0);
    for (int i = 0; i < 20000; ++i) {
      const double a = u(g), mach = um(g);
      double cl, cd;
      lk.eval(*af, a, mach, cl, cd);
      const SectionCoefficients ref = af->coefficients(a, mach);
      ASSERT_NEAR(cl, ref.cl, 1e-12) << c.file << " alpha " << a;
      ASSERT_NEAR(cd, ref.cd, 1e-12) << c.file << " alpha " << a;
    }
  }
}

// Reference: a dense brute-force scan of eq. 12, g(li) = 2 li sqrt(mu^2 + (lc + li)^2) - CT, for its first
// sign change from li = 0 (the smallest-|lambda_i| root, momentum-theory windmill branch), in the region
// where several roots exist (descent, lc < 0, small mu). The solver must return that root (to 1e-12),
// with or without a starting guess (any guess gives the same root).
TEST(RotorUnit, GlauertReturnsSmallestRootForAnyGuess) {
  int multi = 0;
  for (double ct : {0.002, 0.006, 0.012})
    for (double lc : {-0.02, -0.06, -0.1, -0.15, -0.25})
      for (double mu : {0.0, 0.005, 0.02, 0.05}) {
        auto g = [&](double li) { return 2.0 * li * std::sqrt(mu * mu + (lc + li) * (lc + li)) - ct; };
        const double upper = -lc + std::sqrt(0.5 * ct) + 0.01;
        constexpr int kN = 100000;
        double root = -1.0;
        int changes = 0;
        for (int i = 1; i <= kN; ++i) {
          const double a = upper * (i - 1) / kN, b = upper * i / kN;
          if ((g(a) < 0.0) != (g(b) < 0.0)) {
            ++changes;
            if (root < 0.0) {  // refine by bisection
              double lo = a, hi = b;
              for (int k = 0; k < 200; ++k) ((g(0.5 * (lo + hi)) < 0.0) ? lo : hi) = 0.5 * (lo + hi);
              root = 0.5 * (lo + hi);
            }
          }
        }
        ASSERT_GT(root, 0.0);
        if (changes > 1) ++multi;
        EXPECT_NEAR(solve_glauert_inflow(ct, mu, lc), root, 1e-12) << ct << " " << lc << " " << mu;
        for (double guess : {0.0, 0.5 * root, root, 2.0 * root, -lc, upper, -0.1})
          EXPECT_NEAR(solve_glauert_inflow(ct, mu, lc, guess), root, 1e-12) << ct << " " << lc << " " << mu << " " << guess;
      }
  EXPECT_GT(multi, 5);  // the set does contain multi-root (windmill) cases
}
