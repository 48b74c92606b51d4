// Integrator order and error-control tests on problems with known solutions.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "fdyn/sim/integrator.hpp"

using namespace fdyn;

namespace {
// Harmonic oscillator x'' = -x, x(0) = 1, x'(0) = 0  =>  x = cos t.
const OdeFunction kOsc = [](double, const Vec& x, Vec& d) {
  d[0] = x[1];
  d[1] = -x[0];
};
double osc_error(IntegratorSettings::Method m, double h, double T) {
  Vec x(2);
  x << 1, 0;
  Integrator in({m, h}, 2);
  in.advance(kOsc, 0, T, x);
  return std::abs(x[0] - std::cos(T));
}
double rk4_error(double h, double T) { return osc_error(IntegratorSettings::Method::rk4, h, T); }
double rk5_error(double h, double T) { return osc_error(IntegratorSettings::Method::rk5, h, T); }
// One step of y' = (k+1) t^k from y(0) = 0 to t = 1: the exact answer is 1.
double quadrature_step(IntegratorSettings::Method m, int k) {
  Vec y(1);
  y << 0.0;
  Integrator in({m, 1.0}, 1);
  in.advance([k](double t, const Vec&, Vec& d) { d[0] = (k + 1) * std::pow(t, k); }, 0, 1, y);
  return y[0];
}
}  // namespace

// Fourth order: halving the step divides the error by 2^4 = 16 (tolerance 15..17).
TEST(Integrator, Rk4IsFourthOrder) {
  const double e1 = rk4_error(0.04, 10), e2 = rk4_error(0.02, 10), e3 = rk4_error(0.01, 10);
  EXPECT_NEAR(e1 / e2, 16.0, 1.0);
  EXPECT_NEAR(e2 / e3, 16.0, 1.0);
}

// Fifth order (the Dormand-Prince 5th-order weights at a fixed step): halving the step divides the
// error by 2^5 = 32 (tolerance 29..35).
TEST(Integrator, Rk5IsFifthOrder) {
  const double e1 = rk5_error(0.2, 10), e2 = rk5_error(0.1, 10), e3 = rk5_error(0.05, 10);
  EXPECT_NEAR(e1 / e2, 32.0, 3.0);
  EXPECT_NEAR(e2 / e3, 32.0, 3.0);
}

// Quadrature order of the weights: one step integrates t^k exactly for k <= 4 (rk5) or k <= 3 (rk4),
// and not for the next power (so the order is exactly the stated one).
TEST(Integrator, FixedStepMethodsIntegratePolynomialsOfTheirOrder) {
  for (int k = 0; k <= 4; ++k) EXPECT_NEAR(quadrature_step(IntegratorSettings::Method::rk5, k), 1.0, 1e-14) << k;
  EXPECT_GT(std::abs(quadrature_step(IntegratorSettings::Method::rk5, 5) - 1.0), 1e-4);
  for (int k = 0; k <= 3; ++k) EXPECT_NEAR(quadrature_step(IntegratorSettings::Method::rk4, k), 1.0, 1e-14) << k;
  EXPECT_GT(std::abs(quadrature_step(IntegratorSettings::Method::rk4, 4) - 1.0), 1e-4);
}

// On an oscillation at 8 steps per period (the rotor's flapping at a 10 ms step), one rk5 step is
// more accurate than two rk4 steps of half the size (12 against 8 evaluations per step length).
TEST(Integrator, Rk5AtTwiceTheStepBeatsRk4OnAnOscillation) {
  const double h = 2 * kPi / 8, T = 20 * kPi;
  EXPECT_LT(rk5_error(h, T), rk4_error(h / 2, T));
}

// Dormand-Prince meets its tolerance: global error on a non-stiff problem within a small multiple of
// rtol over 10 periods, and the step count drops when the tolerance is loosened.
TEST(Integrator, Dopri5MeetsTolerance) {
  for (double tol : {1e-6, 1e-9}) {
    Vec x(2);
    x << 1, 0;
    IntegratorSettings s;
    s.method = IntegratorSettings::Method::dopri5;
    s.rtol = tol;
    s.atol = tol;
    s.max_step = 1.0;
    Integrator in(s, 2);
    const double T = 20 * kPi;
    in.advance(kOsc, 0, T, x);
    EXPECT_LT(std::abs(x[0] - std::cos(T)), 50 * tol) << "tol " << tol;
    EXPECT_GT(in.stats().steps, 10);
  }
}

// Exponential decay y' = -50 y from 1: stays within tolerance and lands exactly on the end time.
TEST(Integrator, Dopri5LandsOnEndTimeAndRejectsSteps) {
  Vec x(1);
  x << 1.0;
  IntegratorSettings s;
  s.method = IntegratorSettings::Method::dopri5;
  s.rtol = 1e-8;
  s.atol = 1e-12;
  s.step = 0.5;  // far too large a first guess: must be rejected and shrunk
  Integrator in(s, 1);
  double t_last = 0;
  in.advance([](double, const Vec& y, Vec& d) { d[0] = -50 * y[0]; }, 0, 0.3, x, [&](double t, Vec&) { t_last = t; });
  EXPECT_EQ(t_last, 0.3);
  EXPECT_NEAR(x[0], std::exp(-15.0), 1e-8 * 50);
  EXPECT_GT(in.stats().rejected, 0);
}

TEST(Integrator, FixedStepLandsExactlyOnUnevenSpan) {
  for (auto [m, evals] : {std::pair{IntegratorSettings::Method::rk4, 4}, std::pair{IntegratorSettings::Method::rk5, 6}}) {
    Vec x(1);
    x << 0.0;
    Integrator in({m, 0.3}, 1);
    double t_last = 0;
    in.advance([](double, const Vec&, Vec& d) { d[0] = 1; }, 0, 1.0, x, [&](double t, Vec&) { t_last = t; });
    EXPECT_EQ(t_last, 1.0);
    EXPECT_NEAR(x[0], 1.0, 1e-15);
    EXPECT_EQ(in.stats().steps, 4);
    EXPECT_EQ(in.stats().evaluations, 4 * evals) << to_string(m);
  }
}
