#include "fdyn/analysis/trim_solver.hpp"

#include <cmath>
#include <sstream>

#include "fdyn/io/errors.hpp"

namespace fdyn {

namespace {
// Line search: trial step fractions 1, 1/2, ... down to 2^-kMaxHalvings.
constexpr int kMaxHalvings = 6;
// LM damping update factors (Nielsen's simple rule).
constexpr double kLambdaDown = 1.0 / 3.0;
constexpr double kLambdaUp = 8.0;
constexpr double kLambdaMax = 1e16;
// A bound binds when the variable is within this fraction of its scale from it.
constexpr double kBoundTol = 1e-9;
}  // namespace

TrimResult solve_trim(const TrimProblem& p, const TrimSettings& s) {
  const int n = static_cast<int>(p.unknowns.size());
  const int m = static_cast<int>(p.residual_names.size());
  if (n == 0 || m == 0 || !p.residual) throw InputError("trim: no unknowns or no residuals");
  Vec sc(n), lo(n), hi(n), w(m);
  TrimResult res;
  res.z.resize(n);
  for (int i = 0; i < n; ++i) {
    const auto& u = p.unknowns[static_cast<std::size_t>(i)];
    if (!(u.lower <= u.upper)) throw InputError("trim: unknown '" + u.name + "' has lower bound above upper bound");
    sc[i] = u.scale > 0 ? u.scale : 1.0;
    lo[i] = u.lower;
    hi[i] = u.upper;
    res.z[i] = std::min(std::max(u.initial, u.lower), u.upper);
  }
  for (int i = 0; i < m; ++i) w[i] = p.residual_scale.empty() ? 1.0 : 1.0 / p.residual_scale[static_cast<std::size_t>(i)];
  auto clamp = [&](Vec z) {
    for (int i = 0; i < n; ++i) z[i] = std::min(std::max(z[i], lo[i]), hi[i]);
    return z;
  };
  Vec r(m);
  auto eval = [&](const Vec& z, Vec& out) {
    p.residual(z, out);
    ++res.evaluations;
    out = out.cwiseProduct(w);
    for (int i = 0; i < m; ++i)
      if (!std::isfinite(out[i])) return false;
    return true;
  };
  if (!eval(res.z, r)) {
    res.message = "residual is not finite at the initial guess";
    res.residual = r.cwiseQuotient(w);
    res.residual_norm = r.norm();
    return res;
  }
  double f = r.squaredNorm();
  double lambda = s.lambda0;
  auto report = [&](int iteration, double lam, double step, double frac) {
    if (!s.trace) return;
    TrimIterate it;
    it.iteration = iteration;
    it.residual_norm = std::sqrt(f);
    it.lambda = lam;
    it.step_norm = step;
    it.step_fraction = frac;
    r.cwiseAbs().maxCoeff(&it.worst_residual);
    it.evaluations = res.evaluations;
    s.trace(it);
  };
  report(0, 0.0, 0.0, 1.0);
  Mat J(m, n);
  Vec rp(m), rm(m);
  Vec g_last = Vec::Zero(n);  // gradient of |r|^2/2 (scaled) at the last linearization
  auto at_lower = [&](int i) { return res.z[i] <= lo[i] + kBoundTol * sc[i]; };
  auto at_upper = [&](int i) { return res.z[i] >= hi[i] - kBoundTol * sc[i]; };
  for (res.iterations = 0; res.iterations < s.max_iterations; ++res.iterations) {
    if (std::sqrt(f) <= s.tolerance) break;
    if (s.cancel && s.cancel->load()) {
      res.message = "interrupted";
      break;
    }
    // Central-difference Jacobian, one-sided at a bound.
    for (int j = 0; j < n; ++j) {
      const double h = s.fd_relative_step * std::max(std::abs(res.z[j]), sc[j]);
      Vec zp = res.z, zm = res.z;
      zp[j] = std::min(res.z[j] + h, hi[j]);
      zm[j] = std::max(res.z[j] - h, lo[j]);
      if (!eval(zp, rp) || !eval(zm, rm)) {
        res.message = "residual not finite while differentiating with respect to '" +
                      p.unknowns[static_cast<std::size_t>(j)].name + "'";
        goto done;
      }
      J.col(j) = (rp - rm) / (zp[j] - zm[j]) * sc[j];  // derivative w.r.t. z/scale
    }
    {
      const Mat JtJ = J.transpose() * J;
      Vec g = J.transpose() * r;
      g_last = g;
      // Active set: a variable at a bound whose descent direction (-g) points out of the box is
      // held there for this step (its row/column decoupled), so the rest of the step is the
      // Gauss-Newton/LM step of the reduced problem instead of a projection of the full one.
      std::vector<bool> held(static_cast<std::size_t>(n), false);
      for (int i = 0; i < n; ++i)
        held[static_cast<std::size_t>(i)] = !(lo[i] < hi[i]) || (at_lower(i) && g[i] > 0) || (at_upper(i) && g[i] < 0);
      bool accepted = false;
      while (!accepted && lambda < kLambdaMax) {
        Mat Ad = JtJ;
        for (int i = 0; i < n; ++i) Ad(i, i) += lambda * std::max(JtJ(i, i), 1e-30);
        for (int i = 0; i < n; ++i) {
          if (!held[static_cast<std::size_t>(i)]) continue;
          Ad.row(i).setZero();
          Ad.col(i).setZero();
          Ad(i, i) = 1.0;
          g[i] = 0.0;
        }
        const Vec dz = -Ad.ldlt().solve(g);  // in scaled units
        if (!dz.allFinite()) {
          lambda *= kLambdaUp;
          continue;
        }
        if (dz.norm() < s.step_tolerance) {
          res.message = "stalled: the step became negligible (a local minimum of |r| or a binding bound)";
          goto done;
        }
        double frac = 1.0;
        for (int k = 0; k <= kMaxHalvings; ++k, frac *= 0.5) {
          const Vec zt = clamp(res.z + frac * dz.cwiseProduct(sc));
          Vec rt(m);
          if (eval(zt, rt) && rt.squaredNorm() < f) {
            res.z = zt;
            r = rt;
            f = rt.squaredNorm();
            accepted = true;
            report(res.iterations + 1, lambda, frac * dz.norm(), frac);
            break;
          }
        }
        lambda = accepted ? std::max(lambda * kLambdaDown, 1e-15) : lambda * kLambdaUp;
      }
      if (!accepted) {
        res.message = "no descent direction (damping exhausted): |r| cannot be reduced further from here";
        break;
      }
    }
  }
done:
  res.residual = r.cwiseQuotient(w);
  res.residual_norm = std::sqrt(f);
  res.converged = res.residual_norm <= s.tolerance;
  if (res.converged) {
    res.message = "converged";
  } else if (res.message.empty()) {
    res.message = "no convergence in " + std::to_string(s.max_iterations) + " iterations";
  }
  for (int i = 0; i < n; ++i) {
    const auto& u = p.unknowns[static_cast<std::size_t>(i)];
    if (!(lo[i] < hi[i])) continue;  // a fixed unknown (lower == upper) is not a bound
    std::ostringstream os;
    const bool lower = at_lower(i), upper = !lower && at_upper(i);
    if (lower) os << u.name << " at its lower bound " << lo[i];
    else if (upper) os << u.name << " at its upper bound " << hi[i];
    if (os.str().empty()) continue;
    res.active_bounds.push_back(os.str());
    // Binding: |r| would decrease by going beyond the bound (first-order optimality of the
    // box-constrained least-squares problem with a multiplier of the right sign).
    if ((lower && g_last[i] > 0) || (upper && g_last[i] < 0)) {
      res.binding.push_back(i);
      if (!res.converged) res.message += "; binding: " + os.str();
    }
  }
  return res;
}

nlohmann::json to_json(const TrimResult& r, const TrimProblem& p) {
  nlohmann::json j;
  j["converged"] = r.converged;
  j["message"] = r.message;
  j["iterations"] = r.iterations;
  j["evaluations"] = r.evaluations;
  j["residual_norm"] = r.residual_norm;
  for (std::size_t i = 0; i < p.unknowns.size(); ++i) j["unknowns"][p.unknowns[i].name] = r.z[static_cast<Eigen::Index>(i)];
  for (std::size_t i = 0; i < p.residual_names.size(); ++i)
    j["residuals"][p.residual_names[i]] = r.residual[static_cast<Eigen::Index>(i)];
  j["active_bounds"] = r.active_bounds;
  return j;
}

}  // namespace fdyn
