//! Steady (periodic) rotor solutions at fixed hub kinematics (see rotor.hpp).
#include <algorithm>
#include <cmath>

#include "fdyn/io/errors.hpp"
#include "fdyn/rotor/rotor.hpp"

namespace fdyn {

namespace {
constexpr int kMaxUnknowns = 6;
// Convergence: scaled residual (flap accelerations / Omega^2, inflow rates / Omega).
constexpr double kTol = 1e-12;
constexpr double kFdStep = 1e-7;  // finite-difference step on angles / inflow ratios

// Average form: unknowns x = [b0, b1c, b1s, inflow...], rates zero.
void residual(const RotorModel& m, const RotorInput& in, const double* x, double* r, RotorLoads& L) {
  RotorState s, d;
  for (int i = 0; i < 3; ++i) s.beta[i] = x[i];
  for (int i = 0; i < m.n_inflow(); ++i) s.inflow[i] = x[3 + i];
  m.evaluate(s, in, d, L);
  const double W = in.omega;
  for (int i = 0; i < 3; ++i) r[i] = d.beta_dot[i] / (W * W);
  for (int i = 0; i < m.n_inflow(); ++i) r[3 + i] = d.inflow[i] / W;
}

RotorSteadyResult solve_average(const RotorModel& m, const RotorInput& in) {
  const int n = 3 + m.n_inflow();
  RotorState s0 = m.initial_state(in);
  double x[kMaxUnknowns] = {s0.beta[0], 0.0, 0.0, s0.inflow[0], 0.0, 0.0};
  double r[kMaxUnknowns], rp[kMaxUnknowns], J[kMaxUnknowns][kMaxUnknowns];
  RotorLoads L;
  RotorSteadyResult res;
  residual(m, in, x, r, L);
  auto norm = [&](const double* v) {
    double a = 0.0;
    for (int i = 0; i < n; ++i) a = std::max(a, std::abs(v[i]));
    return a;
  };
  double rn = norm(r);
  for (int it = 0; it < 60 && rn > kTol; ++it) {
    res.iterations = it + 1;
    for (int j = 0; j < n; ++j) {
      double xp[kMaxUnknowns];
      std::copy(x, x + n, xp);
      xp[j] += kFdStep;
      RotorLoads Lp;
      residual(m, in, xp, rp, Lp);
      for (int i = 0; i < n; ++i) J[i][j] = (rp[i] - r[i]) / kFdStep;
    }
    Eigen::MatrixXd A(n, n);
    Eigen::VectorXd b(n);
    for (int i = 0; i < n; ++i) {
      b(i) = -r[i];
      for (int j = 0; j < n; ++j) A(i, j) = J[i][j];
    }
    const Eigen::VectorXd dx = A.colPivHouseholderQr().solve(b);
    // Damped step (halving) so that the residual decreases; steps capped at 0.2 rad / 0.05 inflow.
    double scale = 1.0;
    const double cap = dx.cwiseAbs().maxCoeff();
    if (cap > 0.2) scale = 0.2 / cap;
    bool ok = false;
    for (int h = 0; h < 30; ++h, scale *= 0.5) {
      double xt[kMaxUnknowns], rt[kMaxUnknowns];
      for (int i = 0; i < n; ++i) xt[i] = x[i] + scale * dx(i);
      RotorLoads Lt;
      residual(m, in, xt, rt, Lt);
      const double rnt = norm(rt);
      if (std::isfinite(rnt) && rnt < rn) {
        std::copy(xt, xt + n, x);
        std::copy(rt, rt + n, r);
        rn = rnt;
        L = Lt;
        ok = true;
        break;
      }
    }
    if (!ok) break;
  }
  res.residual = rn;
  res.converged = rn <= 1e-9;
  for (int i = 0; i < 3; ++i) res.state.beta[i] = x[i];
  for (int i = 0; i < m.n_inflow(); ++i) res.state.inflow[i] = x[3 + i];
  res.loads = L;
  return res;
}
}  // namespace

RotorSteadyResult solve_steady(const RotorModel& m, const RotorInput& in, int max_revolutions) {
  if (!(in.omega > 0.0)) throw NumericalError("rotor steady solution: rotor speed must be > 0");
  if (m.params().options.load_form == LoadForm::revolution_average) {
    RotorSteadyResult r = solve_average(m, in);
    if (!r.converged)
      throw NumericalError("rotor steady solution (revolution average) did not converge: residual " +
                           std::to_string(r.residual));
    return r;
  }
  // Individual blades: start from the harmonic solution, then march in time until periodic.
  RotorOptions oa = m.params().options;
  oa.load_form = LoadForm::revolution_average;
  const RotorModel ma = m.with_options(oa);
  const RotorSteadyResult ra = solve_average(ma, in);
  const int N = m.params().n_blades;
  const double W = in.omega;
  RotorState x;
  for (int k = 0; k < N; ++k) {
    const double psi = 2.0 * kPi * k / N;
    x.beta[k] = ra.state.beta[0] + ra.state.beta[1] * std::cos(psi) + ra.state.beta[2] * std::sin(psi);
    x.beta_dot[k] = W * (-ra.state.beta[1] * std::sin(psi) + ra.state.beta[2] * std::cos(psi));
  }
  x.inflow = ra.state.inflow;
  const int steps = std::max(4 * m.params().options.n_azimuth, 144);  // per revolution
  const double dt = 2.0 * kPi / (W * steps);
  const int n = m.state_size();
  double xv[2 * kRotorMaxBlades + kRotorInflowStates], k1[2 * kRotorMaxBlades + kRotorInflowStates],
      k2[2 * kRotorMaxBlades + kRotorInflowStates], k3[2 * kRotorMaxBlades + kRotorInflowStates],
      k4[2 * kRotorMaxBlades + kRotorInflowStates], xt[2 * kRotorMaxBlades + kRotorInflowStates],
      xprev[2 * kRotorMaxBlades + kRotorInflowStates];
  m.pack(x, xv);
  RotorInput ii = in;
  auto f = [&](double psi, const double* xs, double* dx, RotorLoads* Lo) {
    RotorState s, d;
    RotorLoads L;
    m.unpack(xs, s);
    ii.azimuth = psi;
    m.evaluate(s, ii, d, L);
    m.pack(d, dx);
    if (Lo) *Lo = L;
  };
  RotorSteadyResult res;
  for (int rev = 0; rev < max_revolutions; ++rev) {
    std::copy(xv, xv + n, xprev);
    RotorLoads mean;
    mean.force_s.setZero();
    mean.moment_s.setZero();
    double thrust = 0, torque = 0, ct = 0, cq = 0, hf = 0, sf = 0, rm = 0, pm = 0, li = 0, a0 = 0, a1 = 0, b1 = 0;
    for (int st = 0; st < steps; ++st) {
      const double psi = 2.0 * kPi * st / steps;
      RotorLoads L;
      f(psi, xv, k1, &L);
      mean.force_s += L.force_s / steps;
      mean.moment_s += L.moment_s / steps;
      thrust += L.thrust / steps; torque += L.torque / steps; ct += L.ct / steps; cq += L.cq / steps;
      hf += L.h_force / steps; sf += L.side_force / steps; rm += L.roll_moment / steps; pm += L.pitch_moment / steps;
      li += L.lambda_i / steps; a0 += L.a0 / steps; a1 += L.a1 / steps; b1 += L.b1 / steps;
      mean.mu = L.mu;
      mean.lambda_c = L.lambda_c;
      const double h = W * dt;  // d psi per step
      for (int i = 0; i < n; ++i) xt[i] = xv[i] + 0.5 * dt * k1[i];
      f(psi + 0.5 * h, xt, k2, nullptr);
      for (int i = 0; i < n; ++i) xt[i] = xv[i] + 0.5 * dt * k2[i];
      f(psi + 0.5 * h, xt, k3, nullptr);
      for (int i = 0; i < n; ++i) xt[i] = xv[i] + dt * k3[i];
      f(psi + h, xt, k4, nullptr);
      for (int i = 0; i < n; ++i) xv[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    mean.thrust = thrust; mean.torque = torque; mean.power = torque * W; mean.ct = ct; mean.cq = cq;
    mean.h_force = hf; mean.side_force = sf; mean.roll_moment = rm; mean.pitch_moment = pm;
    mean.lambda_i = li; mean.lambda = mean.lambda_c + li; mean.a0 = a0; mean.a1 = a1; mean.b1 = b1;
    double diff = 0.0;
    for (int i = 0; i < n; ++i) {
      if (!std::isfinite(xv[i]))
        throw NumericalError("rotor steady solution (individual blades) diverged in revolution " +
                             std::to_string(rev + 1) + ": the flap/inflow state is no longer finite");
      diff = std::max(diff, std::abs(xv[i] - xprev[i]) / (i >= N && i < 2 * N ? W : 1.0));
    }
    res.loads = mean;
    res.iterations = rev + 1;
    res.residual = diff;
    if (diff < 1e-10 && rev >= 2) {
      res.converged = true;
      break;
    }
  }
  m.unpack(xv, res.state);
  if (!res.converged && res.residual > 1e-6)
    throw NumericalError("rotor steady solution (individual blades) not periodic after " +
                         std::to_string(max_revolutions) + " revolutions: change per revolution " +
                         std::to_string(res.residual));
  res.converged = true;
  return res;
}

}  // namespace fdyn
