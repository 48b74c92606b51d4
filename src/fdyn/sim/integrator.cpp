#include "fdyn/sim/integrator.hpp"

#include <cmath>
#include <sstream>

#include "fdyn/io/errors.hpp"

namespace fdyn {

const char* to_string(IntegratorSettings::Method m) {
  switch (m) {
    case IntegratorSettings::Method::rk4: return "rk4";
    case IntegratorSettings::Method::rk5: return "rk5";
    case IntegratorSettings::Method::dopri5: return "dopri5";
  }
  return "?";
}

IntegratorSettings read_integrator(const ConfigNode& n) {
  n.expect_keys({"method", "step", "rtol", "atol", "max_step", "min_step"});
  IntegratorSettings s;
  const auto m = n["method"].choice({"rk4", "rk5", "dopri5"});
  using M = IntegratorSettings::Method;
  s.method = m == "rk4" ? M::rk4 : m == "rk5" ? M::rk5 : M::dopri5;
  if (fixed_step(s.method)) {
    s.step = n["step"].in_range(1e-7, 1.0, Dim::time);
    for (const char* k : {"rtol", "atol", "max_step", "min_step"})  // settings of the adaptive method only
      if (n.has(k))
        throw InputError(n[k].where() + ": field '" + n[k].field() + "' is not used by method " + m +
                         " (fixed step); remove it or use method: dopri5");
  } else {
    if (n.has("step")) s.step = n["step"].in_range(1e-9, 10.0, Dim::time);
    if (n.has("rtol")) s.rtol = n["rtol"].in_range(1e-14, 1e-1);
    if (n.has("atol")) s.atol = n["atol"].in_range(1e-16, 1.0);
    if (n.has("max_step")) s.max_step = n["max_step"].in_range(1e-6, 100.0, Dim::time);
    if (n.has("min_step")) s.min_step = n["min_step"].in_range(1e-15, 1e-3, Dim::time);
  }
  return s;
}

namespace {
// Dormand-Prince 5(4) coefficients (Dormand & Prince 1980, Table 2): nodes c, stage weights a,
// 5th-order weights b (b2 = 0, and b7 = 0: the 5th-order solution needs six stages), and the
// differences e of the 5th- and 4th-order weights (error estimate of dopri5).
constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
constexpr double a21 = 1.0 / 5;
constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561, a54 = -212.0 / 729;
constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176, a65 = -5103.0 / 18656;
constexpr double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784, b6 = 11.0 / 84;
constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200, e6 = 22.0 / 525,
                 e7 = -1.0 / 40;
}  // namespace

Integrator::Integrator(IntegratorSettings s, std::size_t n)
    : s_(s), h_next_(s.step), k1_(n), k2_(n), k3_(n), k4_(n), k5_(n), k6_(n), k7_(n), xt_(n), xn_(n), err_(n) {}

void Integrator::rk4_step(const OdeFunction& f, double t, double h, Vec& x, const Vec* k1) {
  if (k1) k1_ = *k1, ++stats_.first_stages_given;
  else f(t, x, k1_);
  xt_ = x + 0.5 * h * k1_;
  f(t + 0.5 * h, xt_, k2_);
  xt_ = x + 0.5 * h * k2_;
  f(t + 0.5 * h, xt_, k3_);
  xt_ = x + h * k3_;
  f(t + h, xt_, k4_);
  x += (h / 6.0) * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
  stats_.evaluations += 4;
  ++stats_.steps;
}

void Integrator::dp_stages(const OdeFunction& f, double t, double h, const Vec& x) {
  xt_ = x + h * a21 * k1_;
  f(t + c2 * h, xt_, k2_);
  xt_ = x + h * (a31 * k1_ + a32 * k2_);
  f(t + c3 * h, xt_, k3_);
  xt_ = x + h * (a41 * k1_ + a42 * k2_ + a43 * k3_);
  f(t + c4 * h, xt_, k4_);
  xt_ = x + h * (a51 * k1_ + a52 * k2_ + a53 * k3_ + a54 * k4_);
  f(t + c5 * h, xt_, k5_);
  xt_ = x + h * (a61 * k1_ + a62 * k2_ + a63 * k3_ + a64 * k4_ + a65 * k5_);
  f(t + h, xt_, k6_);
  xn_ = x + h * (b1 * k1_ + b3 * k3_ + b4 * k4_ + b5 * k5_ + b6 * k6_);
}

void Integrator::rk5_step(const OdeFunction& f, double t, double h, Vec& x, const Vec* k1) {
  if (k1) k1_ = *k1, ++stats_.first_stages_given;
  else f(t, x, k1_);
  dp_stages(f, t, h, x);
  x = xn_;
  stats_.evaluations += 6;
  ++stats_.steps;
}

void Integrator::advance(const OdeFunction& f, double t0, double t1, Vec& x,
                         const std::function<void(double, Vec&)>& after_step, const Vec* f0) {
  if (!(t1 > t0)) return;
  if (fixed_step(s_.method)) {
    // Whole number of equal steps no longer than `step`: lands on t1 without a sliver step.
    const double span = t1 - t0;
    const long n = std::max(1L, static_cast<long>(std::ceil(span / s_.step - 1e-9)));
    const double h = span / static_cast<double>(n);
    for (long i = 0; i < n; ++i) {
      const double t = t0 + static_cast<double>(i) * h;
      const Vec* k1 = i == 0 ? f0 : nullptr;
      if (s_.method == IntegratorSettings::Method::rk4) rk4_step(f, t, h, x, k1);
      else rk5_step(f, t, h, x, k1);
      if (after_step) after_step(i + 1 == n ? t1 : t + h, x);
    }
    return;
  }
  double t = t0;
  if (f0) k1_ = *f0, ++stats_.first_stages_given;
  else f(t, x, k1_);
  ++stats_.evaluations;
  double h = std::min(h_next_, s_.max_step);
  double err_prev = 1e-4;
  while (t < t1) {
    bool last = false;
    if (t + h >= t1 || t + 1.01 * h >= t1) {
      h = t1 - t;
      last = true;
    }
    dp_stages(f, t, h, x);
    f(t + h, xn_, k7_);
    stats_.evaluations += 6;
    err_ = h * (e1 * k1_ + e3 * k3_ + e4 * k4_ + e5 * k5_ + e6 * k6_ + e7 * k7_);
    double sum = 0.0;
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      const double sc = s_.atol + s_.rtol * std::max(std::abs(x[i]), std::abs(xn_[i]));
      const double r = err_[i] / sc;
      sum += r * r;
    }
    const double en = std::sqrt(sum / static_cast<double>(std::max<Eigen::Index>(1, x.size())));
    if (!std::isfinite(en)) {
      h *= 0.25;
    } else if (en <= 1.0) {
      t = last ? t1 : t + h;
      x = xn_;
      k1_ = k7_;  // FSAL
      ++stats_.steps;
      if (after_step) {
        after_step(t, x);
        f(t, x, k1_);  // the state may have been normalised
        ++stats_.evaluations;
      }
      // PI controller (Hairer II.4, beta = 0.04).
      const double fac = 0.9 * std::pow(std::max(en, 1e-10), -0.7 / 5.0) * std::pow(err_prev, 0.04);
      err_prev = std::max(en, 1e-4);
      const double hn = h * std::clamp(fac, 0.2, 5.0);
      if (!last) h = std::min(hn, s_.max_step);
      else h_next_ = std::min(hn, s_.max_step);
      continue;
    } else {
      ++stats_.rejected;
      h *= std::clamp(0.9 * std::pow(en, -0.2), 0.1, 0.9);
    }
    if (h < s_.min_step) {
      std::ostringstream os;
      os << "adaptive integrator: step size fell below " << s_.min_step << " s at t = " << t
         << " s (the equations are stiff or the state is diverging)";
      throw NumericalError(os.str());
    }
  }
}

}  // namespace fdyn
