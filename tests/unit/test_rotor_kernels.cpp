//! The SIMD blade-element kernels (rotor/blade_kernel.hpp): the baseline (two lanes), the AVX2 form
//! (four lanes) and the AVX-512 blade pass (eight lanes), chosen at run time, against a scalar
//! reference written here, bit for bit, and whole rotor evaluations at every level. The levels this
//! machine has all run (the baseline is called directly, not through the CPU check).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "fdyn/build_info.hpp"
#include "fdyn/rotor/blade_kernel.hpp"
#include "fdyn/rotor/rotor.hpp"
#include "fdyn/rotor/section_lookup.hpp"

using namespace fdyn;
using rotor_detail::BladeKernelInput;
using rotor_detail::BladeSums;
using rotor_detail::ElementArrays;
using rotor_detail::SimdLevel;

namespace {
const std::string kData = std::string(FDYN_SOURCE_DIR) + "/data/";

// The scalar element loop (the operations of RotorModel::blade_loads' reference loop, exact-angle
// theory): atan2_fast, SectionLookup::eval, sums in element order over the first (n + 1) / 2
// elements and over the rest, then the two halves added.
BladeSums scalar_reference(const ElementArrays& A, int n, const rotor_detail::SectionLookup& lk, const Airfoil& af,
                           const BladeKernelInput& in) {
  BladeSums h[2] = {};
  for (int k = 0; k < n; ++k) {
    BladeSums& r = h[k < (n + 1) / 2 ? 0 : 1];
    const double vi = (in.l0 + in.grad * A.rbar[k]) * in.kind;
    const double UT = in.T0 + in.T1 * A.rho[k];
    const double UP = in.P0 + in.P1 * A.rho[k] + vi * in.cb;
    const double U2 = UT * UT + UP * UP;
    if (U2 < 1e-12) continue;
    const double U = std::sqrt(U2);
    const double al = in.theta_b + A.twist[k] - atan2_fast(UP, UT);
    double cl, cd;
    lk.eval(af, al, 0.0, cl, cd);
    const double q = in.rho_air * A.half_c_w[k] * U;
    const double fn = q * (cl * UT - cd * UP);
    const double ft = -q * (cd * UT + cl * UP);
    r.fn += fn;
    r.ft += ft;
    if (in.radial_drag) r.fb += in.rho_air * A.half_c_w[k] * cd * U * (in.R0 - vi * in.sb);
    r.m_flap += A.rho[k] * fn;
    r.m_lag += A.rho[k] * ft;
    r.m_rt += A.r[k] * fn;
    r.q_shaft -= (in.e + A.rho[k] * in.cb) * ft;
  }
  return BladeSums{h[0].ft + h[1].ft,         h[0].fn + h[1].fn,   h[0].fb + h[1].fb,
                   h[0].m_flap + h[1].m_flap, h[0].m_lag + h[1].m_lag, h[0].m_rt + h[1].m_rt,
                   h[0].q_shaft + h[1].q_shaft};
}

// A blade of n elements on 0.3..2.5 m (the padding repeats the last element with no chord); the
// chord weight and the twist of element k from the functions, called in element order.
template <class Chord, class Twist>
ElementArrays blade_arrays(int n, Chord half_c_w, Twist twist) {
  ElementArrays A{};
  for (int k = 0; k < rotor_detail::kPaddedElements; ++k) {
    const int j = std::min(k, n - 1);
    A.r[k] = 0.3 + 2.2 * (j + 0.5) / n;
    A.rho[k] = A.r[k] - 0.1;
    A.rbar[k] = A.r[k] / 2.5;
    A.half_c_w[k] = k < n ? half_c_w(k) : 0.0;
    A.twist[k] = twist(k);
  }
  return A;
}

void expect_same(const BladeSums& a, const BladeSums& b, const char* what) {
  EXPECT_EQ(a.fn, b.fn) << what;
  EXPECT_EQ(a.ft, b.ft) << what;
  EXPECT_EQ(a.fb, b.fb) << what;
  EXPECT_EQ(a.m_flap, b.m_flap) << what;
  EXPECT_EQ(a.m_lag, b.m_lag) << what;
  EXPECT_EQ(a.m_rt, b.m_rt) << what;
  EXPECT_EQ(a.q_shaft, b.q_shaft) << what;
}
}  // namespace

// Random blades (forward and reverse flow, large angles that need wrapping, zero-velocity elements,
// 2..64 elements) through both kernels and the scalar reference: equal with ==.
TEST(RotorKernels, KernelsAreBitIdenticalToTheScalarLoop) {
  const AirfoilPtr af = load_airfoil(kData + "airfoils/naca23012.yaml");
  rotor_detail::SectionLookup lk;
  lk.build(*af);
  ASSERT_TRUE(lk.all_exact());
  const bool have_avx2 = rotor_detail::simd_level_available(SimdLevel::avx2);
  if (have_avx2) {
    EXPECT_NE(rotor_detail::blade_kernel(SimdLevel::avx2), &rotor_detail::blade_kernel_baseline);
  }
  std::mt19937_64 g(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int compared_avx2 = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const int n = 2 + trial % 63;
    const ElementArrays A =
        blade_arrays(n, [&](int) { return 0.02 * (1.0 + 0.3 * u(g)); }, [&](int) { return 0.3 * u(g); });
    BladeKernelInput in{};
    in.T0 = 30.0 * u(g);
    in.T1 = trial % 4 == 0 ? -80.0 * std::abs(u(g)) : 80.0 * u(g);  // reverse flow on part of the blade
    in.P0 = 20.0 * u(g);
    in.P1 = 5.0 * u(g);
    in.R0 = 10.0 * u(g);
    in.theta_b = trial % 9 == 0 ? 7.0 * u(g) : 0.4 * u(g);  // beyond +-pi: wrapped
    in.cb = std::cos(0.2 * u(g));
    in.sb = std::sin(0.2 * u(g));
    in.e = 0.1;
    in.l0 = 0.05 * u(g);
    in.grad = 0.02 * u(g);
    in.kind = 200.0;
    in.rho_air = 1.1;
    in.radial_drag = trial % 2 == 0;
    if (trial % 11 == 0) {  // U = 0 at some elements: skipped
      in.T0 = in.T1 = in.P1 = 0.0;
      in.P0 = -(in.l0 + in.grad * A.rbar[1]) * in.kind * in.cb;
      in.grad = 0.0;
    }
    const BladeSums ref = scalar_reference(A, n, lk, *af, in);
    BladeSums base{};
    rotor_detail::blade_kernel_baseline(A, n, lk.grid_nodes(), in, base);
    expect_same(base, ref, "baseline");
    if (have_avx2) {
      BladeSums wide{};
      rotor_detail::blade_kernel(SimdLevel::avx2)(A, n, lk.grid_nodes(), in, wide);
      expect_same(wide, ref, "avx2");
      ++compared_avx2;
    }
    if (::testing::Test::HasFailure()) break;
  }
  if (!have_avx2) GTEST_SKIP() << "no AVX2 on this CPU: the baseline kernel was checked alone";
  EXPECT_EQ(compared_avx2, 3000);
}

// The blade pass of an individual-blade evaluation (all blades in one call, one per lane; with
// AVX-512 each blade's two element halves side by side) against the blades one at a time
// (blade_loads, the scalar flap equation, hub-load sums and acceleration response): == for 1 to 8
// blades, an even and an odd number of elements, both senses of rotation, every level, random
// states and hub motion, with and without the acceleration response.
TEST(RotorKernels, BladePassIsBitIdenticalToBladeByBlade) {
  const RotorModel shipped = RotorModel::load(kData + "rotors/paper000_rotor.yaml");
  if (rotor_detail::simd_level_available(SimdLevel::avx512)) {
    EXPECT_NE(rotor_detail::blade_pass(SimdLevel::avx512), rotor_detail::blade_pass(SimdLevel::avx2));
  }
  std::mt19937_64 g(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int compared = 0;
  for (int blades = 1; blades <= kRotorMaxBlades; ++blades)
    for (int sense : {1, -1}) {
      RotorParams p = shipped.params();
      p.n_blades = blades;
      p.sense = sense;
      p.options.load_form = LoadForm::individual_blades;
      p.options.n_radial = sense > 0 ? 10 : 7;
      const RotorModel m(p);
      for (SimdLevel level : {SimdLevel::baseline, SimdLevel::avx2, SimdLevel::avx512}) {
        const RotorModel lanes = m.with_simd_level(level), one = lanes.with_blade_pass(false);
        for (int trial = 0; trial < 20; ++trial) {
          RotorInput in;
          in.omega = m.params().omega_nominal * (1.0 + 0.1 * u(g));
          in.azimuth = 3.0 * u(g);
          in.collective = deg2rad(8.0 + 6.0 * u(g));
          in.cyclic_cos = deg2rad(2.0 * u(g));
          in.cyclic_sin = deg2rad(3.0 * u(g));
          in.v_air_s = Vec3(60.0 * u(g), 10.0 * u(g), 20.0 * u(g));
          in.omega_s = Vec3(0.3 * u(g), 0.3 * u(g), 0.3 * u(g));
          in.omega_dot_s = Vec3(u(g), u(g), u(g));
          in.specific_force_s = Vec3(2.0 * u(g), 9.8 + 3.0 * u(g), 2.0 * u(g));
          RotorState x = m.initial_state(in);
          for (int k = 0; k < blades; ++k) {
            x.beta[k] = 0.1 * u(g);
            x.beta_dot[k] = u(g);
          }
          x.inflow[0] = 0.05 + 0.03 * u(g);
          for (bool with_accel : {false, true}) {
            RotorState d0, d1;
            RotorLoads l0, l1;
            RotorAccelerationResponse a0, a1;
            lanes.evaluate(x, in, d0, l0, with_accel ? &a0 : nullptr);
            one.evaluate(x, in, d1, l1, with_accel ? &a1 : nullptr);
            for (int k = 0; k < blades; ++k) {
              ASSERT_EQ(d0.beta[k], d1.beta[k]);
              ASSERT_EQ(d0.beta_dot[k], d1.beta_dot[k]) << blades << " blades, blade " << k;
            }
            ASSERT_EQ(d0.inflow[0], d1.inflow[0]);
            for (int j = 0; j < 3; ++j) {
              ASSERT_EQ(l0.force_s[j], l1.force_s[j]) << blades << " blades, force " << j;
              ASSERT_EQ(l0.moment_s[j], l1.moment_s[j]) << blades << " blades, moment " << j;
            }
            ASSERT_EQ(l0.torque, l1.torque);
            ASSERT_EQ(l0.ct, l1.ct);
            ASSERT_EQ(l0.pitch_moment, l1.pitch_moment);
            ASSERT_EQ(l0.roll_moment, l1.roll_moment);
            ASSERT_EQ(l0.element_evaluations, l1.element_evaluations);
            if (with_accel) {
              ASSERT_EQ(a0.rank, blades);
              ASSERT_EQ(a1.rank, blades);
              ASSERT_TRUE(a0.u.leftCols(blades) == a1.u.leftCols(blades));
              ASSERT_TRUE(a0.g.leftCols(blades) == a1.g.leftCols(blades));
              ASSERT_TRUE(a0.flap.topRows(blades) == a1.flap.topRows(blades));
            }
            ++compared;
          }
        }
      }
    }
  EXPECT_EQ(compared, 8 * 2 * 3 * 20 * 2);
}

// A huge blade angle (beyond kWrapLimit: reduced by one remainder) gives the scalar reference's
// finite sums at both levels; a non-finite one gives NaN sums, never an index outside the grid.
TEST(RotorKernels, HugeAndNonFiniteAngles) {
  const AirfoilPtr af = load_airfoil(kData + "airfoils/naca23012.yaml");
  rotor_detail::SectionLookup lk;
  lk.build(*af);
  ASSERT_TRUE(lk.all_exact());
  const int n = 10;
  const ElementArrays A = blade_arrays(n, [](int) { return 0.02; }, [](int k) { return -0.01 * k; });
  BladeKernelInput in{};
  in.T0 = 5.0;
  in.T1 = 70.0;
  in.P0 = 3.0;
  in.cb = 1.0;
  in.kind = 200.0;
  in.rho_air = 1.2;
  const bool have_avx2 = rotor_detail::simd_level_available(SimdLevel::avx2);
  for (double theta : {1e12, -3e300, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()}) {
    in.theta_b = theta;
    const BladeSums ref = scalar_reference(A, n, lk, *af, in);
    std::vector<BladeSums> got(1);
    rotor_detail::blade_kernel_baseline(A, n, lk.grid_nodes(), in, got[0]);
    if (have_avx2) {
      got.emplace_back();
      rotor_detail::blade_kernel(SimdLevel::avx2)(A, n, lk.grid_nodes(), in, got.back());
    }
    for (const BladeSums& b : got) {
      if (std::isfinite(theta)) {
        EXPECT_TRUE(std::isfinite(ref.fn)) << theta;
        expect_same(b, ref, "huge angle");
      } else {
        EXPECT_TRUE(std::isnan(b.fn) && std::isnan(b.ft) && std::isnan(b.m_flap)) << theta;
      }
    }
  }
}

// The whole rotor at every level: the same derivatives and hub loads (==), both load forms, with
// shaft motion and the hub acceleration response.
TEST(RotorKernels, RotorEvaluationIsTheSameAtEveryLevel) {
  const RotorModel shipped = RotorModel::load(kData + "rotors/paper000_rotor.yaml");
  EXPECT_EQ(rotor_detail::blade_kernel(SimdLevel::baseline), &rotor_detail::blade_kernel_baseline);
  for (LoadForm form : {LoadForm::individual_blades, LoadForm::revolution_average}) {
    RotorOptions o = shipped.params().options;
    o.load_form = form;
    const RotorModel m = shipped.with_options(o);
    const RotorModel base = m.with_simd_level(SimdLevel::baseline);
    EXPECT_EQ(base.simd_level(), SimdLevel::baseline);
    for (SimdLevel level : {SimdLevel::avx2, SimdLevel::avx512}) {
    const RotorModel wide = m.with_simd_level(level);
    RotorInput in;
    in.omega = m.params().omega_nominal;
    in.collective = deg2rad(9.0);
    in.cyclic_cos = deg2rad(1.0);
    in.cyclic_sin = deg2rad(-2.0);
    in.v_air_s = Vec3(-35.0, -3.0, 4.0);
    in.omega_s = Vec3(0.1, -0.05, 0.2);
    in.omega_dot_s = Vec3(0.3, 0.1, -0.2);
    in.specific_force_s = Vec3(0.5, 9.9, -0.3);
    RotorState x = m.initial_state(in);
    for (int i = 0; i < m.n_flap(); ++i) {
      x.beta[i] = 0.04 + 0.01 * i;
      x.beta_dot[i] = -0.3 + 0.2 * i;
    }
    for (double az : {0.0, 0.7, 2.9}) {
      in.azimuth = az;
      RotorState d0, d1;
      RotorLoads l0, l1;
      RotorAccelerationResponse a0, a1;
      base.evaluate(x, in, d0, l0, &a0);
      wide.evaluate(x, in, d1, l1, &a1);
      EXPECT_GT(l0.element_evaluations, 0);
      for (int i = 0; i < m.n_flap(); ++i) EXPECT_EQ(d0.beta_dot[i], d1.beta_dot[i]);
      EXPECT_EQ(d0.inflow[0], d1.inflow[0]);
      for (int j = 0; j < 3; ++j) {
        EXPECT_EQ(l0.force_s[j], l1.force_s[j]);
        EXPECT_EQ(l0.moment_s[j], l1.moment_s[j]);
      }
      EXPECT_EQ(l0.torque, l1.torque);
      EXPECT_TRUE(a0.load() == a1.load());
      EXPECT_TRUE(a0.flap == a1.flap);
    }
    }
  }
}
