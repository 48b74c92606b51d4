//! Momentum-theory inflow helpers of the blade-element rotor (declared in rotor.hpp): the Glauert
//! inflow equation solved in closed brackets, and Prandtl's tip-loss factor.
#include <algorithm>
#include <cmath>
#include <limits>

#include "fdyn/io/errors.hpp"
#include "fdyn/rotor/rotor.hpp"

namespace fdyn {

double solve_glauert_inflow(double ct, double mu, double lambda_c) {
  return solve_glauert_inflow(ct, mu, lambda_c, std::numeric_limits<double>::quiet_NaN());
}

double solve_glauert_inflow(double ct, double mu, double lambda_c, double guess) {
  if (!(std::isfinite(ct) && std::isfinite(mu) && std::isfinite(lambda_c)))
    throw NumericalError("Glauert inflow: non-finite input");
  if (ct == 0.0) return 0.0;
  if (ct < 0.0) return -solve_glauert_inflow(-ct, mu, -lambda_c, -guess);  // mirror: lambda_i -> -lambda_i
  mu = std::abs(mu);
  // g(li) = 2 li sqrt(mu^2 + (lc + li)^2) - CT; g(0) = -CT < 0 and g(U) >= 0 at
  // U = max(0, -lc) + sqrt(CT/2) (see rotor.hpp); take the first sign change from 0.
  // (sqrt of the sum of squares instead of hypot: all terms are O(1) ratios, no overflow.)
  auto g = [&](double li) { return 2.0 * li * std::sqrt(mu * mu + (lambda_c + li) * (lambda_c + li)) - ct; };
  // (Widened by 1 %: in hover U is the root itself, and a bracket end on the root would turn Newton's
  // steps from above into bisection. g(1.01 U) >= 0 as well, g increasing there.)
  const double upper = 1.01 * (std::max(0.0, -lambda_c) + std::sqrt(0.5 * ct));
  double lo = 0.0, hi = upper;
  // Monotonicity: with u = lc + li and s = sqrt(mu^2 + u^2), g'(li) s / 2 = mu^2 + 2 u^2 - lc u, a
  // quadratic in u. Unless lc < 0 and lc^2 >= 8 mu^2 it has no real roots and g increases on li >= 0;
  // otherwise g increases up to li1 = u1 - lc, decreases to li2 = u2 - lc and increases again
  // (u1,2 = (lc -+ sqrt(lc^2 - 8 mu^2))/4 < 0): the first root lies in [0, li1] if g(li1) >= 0, else in
  // [max(0, li2), upper]; both brackets are monotonic (windmill / vortex-ring branches, exact).
  if (lambda_c < 0.0 && lambda_c * lambda_c >= 8.0 * mu * mu) {
    const double d = std::sqrt(lambda_c * lambda_c - 8.0 * mu * mu);
    const double li1 = 0.25 * (lambda_c - d) - lambda_c, li2 = 0.25 * (lambda_c + d) - lambda_c;
    if (li1 > 0.0 && g(li1) >= 0.0) {
      hi = std::min(li1, upper);
    } else {
      lo = std::max(0.0, std::min(li2, upper));
    }
  }
  // Safeguarded Newton within [lo, hi] (g(lo) < 0 <= g(hi)), from the guess when it lies inside.
  // With u = lc + x, s^2 = mu^2 + u^2 and h = s^2 + x u: g' = 2 h / s, g'' = (4 u s^2 + 2 x mu^2) / s^3,
  // so the step g / g' = g s / (2 h) takes one division. Converged when the error left after the
  // step, about |g''| / (2 g') step^2 = |4 u s^2 + 2 x mu^2| step^2 / (4 s^2 h) (quadratic
  // convergence), is below kNewtonTolerance, or when the step or the bracket is below round-off.
  constexpr double kNewtonTolerance = 1e-17;
  double x = (guess > lo && guess < hi) ? guess : 0.5 * (lo + hi);
  for (int it = 0; it < 200; ++it) {
    const double u = lambda_c + x;
    const double s2 = mu * mu + u * u;
    const double s = std::sqrt(s2);
    const double gx = 2.0 * x * s - ct;
    if (gx < 0.0) lo = x; else hi = x;
    const double h = s2 + x * u;
    const bool newton = s > 0.0 && h > 0.0;  // g' > 0
    double xn = newton ? x - gx * s / (2.0 * h) : 0.5 * (lo + hi);
    // Converged Newton step: accept it before the bracket test (a converged iterate sits on a bracket
    // end, and rejecting it would restart bisection from the far end).
    const double step = std::abs(xn - x);
    if (newton && step <= 1e-6 &&
        std::abs(4.0 * u * s2 + 2.0 * x * mu * mu) * step * step <= 4.0 * s2 * h * kNewtonTolerance)
      return xn;
    if (!(xn > lo && xn < hi)) xn = 0.5 * (lo + hi);
    if (std::abs(xn - x) <= 1e-15 * std::max(1.0, std::abs(x)) || hi - lo < 1e-16) return xn;
    x = xn;
  }
  return x;
}

double prandtl_tip_loss(int n_blades, double rbar, double phi) {
  if (rbar >= 1.0) return 0.0;
  if (phi <= 0.0) return 1.0;
  const double f = 0.5 * n_blades * (1.0 - rbar) / (rbar * phi);
  return (2.0 / kPi) * std::acos(std::clamp(std::exp(-f), 0.0, 1.0));
}

}  // namespace fdyn

namespace fdyn {

double paper_inflow_blend(double mu) {
  // The paper uses the Drees form "for mu > 0.15" and tip loss in axial flight; a C1 blend over
  // 0.10 <= mu <= 0.20 keeps trim and time histories free of a jump at the switch.
  constexpr double kLow = 0.10, kHigh = 0.20;
  const double t = std::clamp((std::abs(mu) - kLow) / (kHigh - kLow), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

double tip_loss_induced_factor(double ct, int n_blades) {
  const double B = std::clamp(1.0 - std::sqrt(2.0 * std::abs(ct)) / std::max(n_blades, 1), 0.8, 1.0);
  return 1.0 / B;
}

}  // namespace fdyn
