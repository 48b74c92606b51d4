// Transfer functions: realization, Tustin and ZOH discretization against analytic truth.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "fdyn/control/elements.hpp"
#include "fdyn/math/transfer_function.hpp"

using namespace fdyn;

namespace {
std::vector<double> step_response(const DiscreteFilter& f, int n) {
  std::vector<double> x(static_cast<std::size_t>(f.order()), 0.0), y;
  for (int k = 0; k < n; ++k) y.push_back(f.step(1.0, x.data()));
  return y;
}
// Analytic unit-step response of wn^2/(s^2 + 2 zeta wn s + wn^2), zeta < 1.
double second_order_step(double t, double wn, double zeta) {
  const double wd = wn * std::sqrt(1 - zeta * zeta);
  return 1.0 - std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t));
}
double second_order_impulse(double t, double wn, double zeta) {
  const double wd = wn * std::sqrt(1 - zeta * zeta);
  return wn / std::sqrt(1 - zeta * zeta) * std::exp(-zeta * wn * t) * std::sin(wd * t);
}
}  // namespace

TEST(ControlTf, RealizationReproducesFrequencyResponse) {
  const TransferFunction tf{{2.0, 3.0, 1.0}, {1.0, 4.0, 5.0, 2.0}};
  const StateSpace ss = realize(tf);
  for (double w : {0.1, 1.0, 7.0}) {
    const std::complex<double> s(0, w);
    const Eigen::MatrixXcd M = s * Eigen::MatrixXcd::Identity(3, 3) - ss.A.cast<std::complex<double>>();
    const std::complex<double> h =
        (ss.C.cast<std::complex<double>>() * M.inverse() * ss.B.cast<std::complex<double>>())(0) + ss.D;
    EXPECT_NEAR(std::abs(h - tf.response(w)), 0.0, 1e-12);
  }
}

// ZOH is exact for a piecewise-constant input: the samples equal the continuous step response
// 1 - exp(-t/tau) to rounding.
TEST(ControlTf, ZohFirstOrderStepIsExact) {
  const double tau = 0.3, T = 0.01;
  const DiscreteFilter f({{1.0}, {tau, 1.0}}, T, Discretization::zoh);
  const auto y = step_response(f, 200);
  for (int k = 0; k < 200; ++k) EXPECT_NEAR(y[k], 1.0 - std::exp(-k * T / tau), 1e-13) << k;
  // pole: exp(a T) with a = -1/tau
  EXPECT_NEAR(f.Ad()(0, 0), std::exp(-T / tau), 1e-15);
}

// Tustin step response of 1/(tau s + 1): closed form y[k] = 1 - p^k/(1 + T/(2 tau)) with
// p = (1 - T/2tau)/(1 + T/2tau). Its error against the continuous response is about
// (T/2) dy/dt, bounded by T/(2 tau) (the first sample).
TEST(ControlTf, TustinFirstOrderStepWithinKnownError) {
  const double tau = 0.3, T = 0.01, a = T / (2 * tau);
  const DiscreteFilter f({{1.0}, {tau, 1.0}}, T, Discretization::tustin);
  const auto y = step_response(f, 300);
  const double p = (1 - a) / (1 + a);
  double max_err = 0;
  for (int k = 0; k < 300; ++k) {
    EXPECT_NEAR(y[k], 1.0 - std::pow(p, k) / (1 + a), 1e-12) << k;
    max_err = std::max(max_err, std::abs(y[k] - (1.0 - std::exp(-k * T / tau))));
  }
  EXPECT_LE(max_err, T / (2 * tau));
  if (std::getenv("FDYN_DEBUG")) std::printf("1st order Tustin: max step error %g, bound T/2tau %g\n", max_err, T / (2 * tau));
  EXPECT_GT(max_err, 0.5 * T / (2 * tau));  // and it is of that order (the test can fail both ways)
}

// Second order: the actuator of paper 000 eq. (41), T1 = 0.03 s, T2 = 0.02 s:
// wn = 1/sqrt(T1 T2) = 40.8 rad/s, zeta = sqrt(T1/T2)/2 = 0.612.
TEST(ControlTf, SecondOrderStepZohExactTustinWithinBound) {
  const double T1 = 0.03, T2 = 0.02, T = 0.005;
  const double wn = 1 / std::sqrt(T1 * T2), zeta = 0.5 * std::sqrt(T1 / T2);
  const auto tf = actuator_tf(T1, T2);
  const auto yz = step_response(DiscreteFilter(tf, T, Discretization::zoh), 100);
  const auto yt = step_response(DiscreteFilter(tf, T, Discretization::tustin), 100);
  double hmax = 0;
  for (int k = 0; k < 1000; ++k) hmax = std::max(hmax, std::abs(second_order_impulse(k * 1e-4, wn, zeta)));
  double max_t = 0;
  for (int k = 0; k < 100; ++k) {
    const double truth = second_order_step(k * T, wn, zeta);
    EXPECT_NEAR(yz[k], truth, 1e-12) << k;
    max_t = std::max(max_t, std::abs(yt[k] - truth));
  }
  // Tustin: error ~ (T/2) |y'| + O(T^2) with |y'| <= max |h(t)|; allow 20 % for the O(T^2) part.
  EXPECT_LE(max_t, 1.2 * 0.5 * T * hmax);
  RecordProperty("tustin_max_step_error", std::to_string(max_t));
  if (std::getenv("FDYN_DEBUG")) std::printf("2nd order Tustin T=5ms: max step error %g, bound %g\n", max_t, 0.6 * T * hmax);
}

TEST(ControlTf, TustinMapsPolesExactly) {
  const double T = 0.02;
  for (double a : {-3.0, -50.0, 2.0}) {
    const DiscreteFilter f({{1.0}, {1.0, -a}}, T, Discretization::tustin);
    EXPECT_NEAR(f.Ad()(0, 0), (1 + a * T / 2) / (1 - a * T / 2), 1e-14) << a;
  }
  // complex pair of the actuator: eig(Ad) = (1 + pT/2)/(1 - pT/2)
  const auto tf = actuator_tf(0.03, 0.02);
  const DiscreteFilter f(tf, T, Discretization::tustin);
  const Eigen::VectorXcd ev = f.Ad().eigenvalues();
  const std::complex<double> p(-25.0, std::sqrt(1 / (0.03 * 0.02) - 625.0));
  const std::complex<double> zd = (1.0 + p * T / 2.0) / (1.0 - p * T / 2.0);
  const double d = std::min(std::abs(ev(0) - zd), std::abs(ev(1) - zd));
  EXPECT_LT(d, 1e-12);
  // ZOH: eig(Ad) = exp(p T)
  const DiscreteFilter g(tf, T, Discretization::zoh);
  const Eigen::VectorXcd eg = g.Ad().eigenvalues();
  EXPECT_LT(std::min(std::abs(eg(0) - std::exp(p * T)), std::abs(eg(1) - std::exp(p * T))), 1e-12);
}

// Tustin maps s = j k tan(wT/2): the discrete response at w equals W(j (2/T) tan(wT/2)); with
// prewarping at w0 the response at w0 equals W(j w0) exactly.
TEST(ControlTf, TustinFrequencyWarpingAndPrewarp) {
  const TransferFunction tf{{1.0, 10.0}, {0.01, 0.3, 1.0}};
  const double T = 0.02;
  const DiscreteFilter plain(tf, T, Discretization::tustin);
  for (double w : {1.0, 20.0, 100.0})
    EXPECT_LT(std::abs(plain.response(w) - tf.response(2 / T * std::tan(w * T / 2))), 1e-12);
  const double w0 = 60.0;
  const DiscreteFilter pw(tf, T, Discretization::tustin, w0);
  EXPECT_LT(std::abs(pw.response(w0) - tf.response(w0)), 1e-12);
  EXPECT_GT(std::abs(plain.response(w0) - tf.response(w0)), 1e-3);  // without prewarping it differs
  EXPECT_THROW(DiscreteFilter(tf, T, Discretization::tustin, 200.0), std::invalid_argument);  // above Nyquist
}

TEST(ControlTf, SteadyStateInitialization) {
  const TransferFunction tf{{2.0, 1.0}, {0.5, 1.5, 1.0}};
  for (auto m : {Discretization::tustin, Discretization::zoh}) {
    const DiscreteFilter f(tf, 0.01, m);
    std::vector<double> x(2);
    ASSERT_TRUE(f.set_steady(3.0, x.data()));
    for (int k = 0; k < 5; ++k) EXPECT_NEAR(f.step(3.0, x.data()), 3.0 * tf.dc_gain(), 1e-12);
  }
  const DiscreteFilter integ({{1.0}, {1.0, 0.0}}, 0.01, Discretization::zoh);
  std::vector<double> x(1, 5.0);
  EXPECT_FALSE(integ.set_steady(1.0, x.data()));
  EXPECT_EQ(x[0], 0.0);
}

TEST(ControlTf, StaticGainAndBiproper) {
  const DiscreteFilter g({{4.0}, {2.0}}, 0.01, Discretization::tustin);
  EXPECT_EQ(g.order(), 0);
  EXPECT_DOUBLE_EQ(g.step(1.5, nullptr), 3.0);
  // lead-lag (s + 1)/(0.1 s + 1): the ZOH keeps the direct feedthrough D = 10
  const DiscreteFilter ll({{1.0, 1.0}, {0.1, 1.0}}, 0.01, Discretization::zoh);
  EXPECT_TRUE(ll.feedthrough());
  EXPECT_NEAR(ll.Dd(), 10.0, 1e-12);
}

TEST(ControlTf, RejectsBadTransferFunctions) {
  EXPECT_THROW(realize({{1.0, 0.0, 0.0}, {1.0, 1.0}}), std::invalid_argument);  // improper
  EXPECT_THROW(realize({{1.0}, {0.0, 1.0}}), std::invalid_argument);            // leading zero
  EXPECT_THROW(realize({{}, {1.0}}), std::invalid_argument);
  EXPECT_THROW(DiscreteFilter({{1.0}, {1.0, 1.0}}, 0.0, Discretization::zoh), std::invalid_argument);
  const auto n = ConfigNode::parse_string("w: {num: [1, 0, 0], den: [1, 2]}\n", "test.yaml");
  try {
    read_transfer_function(n["w"]);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("improper"), std::string::npos) << e.what();
  }
  const auto m = ConfigNode::parse_string("w: {num: [1], denom: [1, 2]}\n", "test.yaml");
  EXPECT_THROW(read_transfer_function(m["w"]), InputError);
}

// Pade approximants of e^{-tau s} are all-pass; the phase of order 1 is -2 atan(x/2), x = w tau,
// which differs from -x by x^3/12 - ...; order 2 differs by about x^5/720 (series of the
// approximant's phase). Paper 000 eq. (42), tau = 0.03 s.
TEST(ControlTf, PadePhaseMatchesDelayAtLowFrequency) {
  const double tau = 0.03;
  for (double w : {2.0, 10.0, 20.0}) {
    const double x = w * tau;
    const auto h1 = pade_delay_tf(tau, 1).response(w), h2 = pade_delay_tf(tau, 2).response(w);
    EXPECT_NEAR(std::abs(h1), 1.0, 1e-14);
    EXPECT_NEAR(std::abs(h2), 1.0, 1e-14);
    const double e1 = std::arg(h1) + x, e2 = std::arg(h2) + x;
    EXPECT_NEAR(e1, x * x * x / 12.0, 0.1 * x * x * x / 12.0) << w;
    EXPECT_NEAR(e2, std::pow(x, 5) / 720.0, 0.1 * std::pow(x, 5) / 720.0 + 1e-15) << w;
  }
}
