#include "fdyn/models/tiltrotor/tiltrotor_trim.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "fdyn/analysis/trim_solver.hpp"
#include "fdyn/io/errors.hpp"

namespace fdyn {

namespace {
//! Typical magnitudes of the unknowns (the solver works in z / scale; Jacobian steps scale too).
constexpr double kAngleScale = 0.1;       //!< [rad] attitude, track and control angles
constexpr double kRotorStateScale = 0.01;  //!< [rad, rad/s, -] harmonic flapping / inflow states
//! Azimuth step of the individual-blade periodic settle (5 deg: see README.md, step study).
constexpr double kSettleAzimuthStep = 5.0 * kPi / 180.0;
//! Angle-of-attack scan of the wing section for its stall angle (max c_l) [rad]: 0..30 deg
//! covers the c_l,max of any conventional section (NACA 2412: ~16 deg), 0.1 deg resolution.
constexpr double kStallScanMax = 30.0 * kPi / 180.0, kStallScanStep = 0.1 * kPi / 180.0;
//! Largest airspeed step of the fallback continuation in speed [m/s] (the trim map's default
//! grid step; converges from the neighbour in <= 10 iterations over the paper-000 map).
constexpr double kContinuationStep = 10.0;
//! Control ranges are widened this many times (about their centres) to confirm that a binding
//! control limit is what prevents the trim (see confirm_control_limit).
constexpr double kRelaxedRangeFactor = 3.0;
//! Below this airspeed a coordinated turn is not defined [m/s].
constexpr double kMinTurnSpeed = 5.0;

std::string fmt_sci(double v) {
  std::ostringstream os;
  os.precision(2);
  os << std::scientific << v;
  return os.str();
}

std::string fmt(double v, int prec = 3) {
  std::ostringstream os;
  os.precision(prec);
  os << std::fixed << v;
  return os.str();
}

//! Individual-blade rotor states from revolution-average (harmonic) states at azimuth psi.
void harmonic_to_blades(const RotorModel& avg, const RotorModel& ib, const double* xa, double psi, double Omega,
                        double* xb) {
  RotorState ra, rb;
  avg.unpack(xa, ra);
  const int N = ib.params().n_blades;
  for (int k = 0; k < N; ++k) {
    const double p = psi + 2.0 * kPi * k / N, c = std::cos(p), s = std::sin(p);
    rb.beta[k] = ra.beta[0] + ra.beta[1] * c + ra.beta[2] * s;
    rb.beta_dot[k] = ra.beta_dot[0] + (ra.beta_dot[1] + Omega * ra.beta[2]) * c + (ra.beta_dot[2] - Omega * ra.beta[1]) * s;
  }
  rb.inflow = ra.inflow;
  ib.pack(rb, xb);
}
}  // namespace

TiltrotorParams with_load_form(const TiltrotorParams& p, LoadForm form) {
  TiltrotorParams q = p;
  for (auto& r : q.rotor) {
    RotorOptions o = r->params().options;
    o.load_form = form;
    r = std::make_shared<const RotorModel>(r->with_options(o));
  }
  return q;
}

double wing_stall_angle(const TiltrotorParams& p) {
  double best = -1e300, at = 0.0;
  for (double al = 0.0; al <= kStallScanMax; al += kStallScanStep) {
    const double cl = p.wing.airfoil->coefficients(al).cl;
    if (cl > best) best = cl, at = al;
  }
  return at;
}

LoadForm load_form_of(const TiltrotorVehicle& v) { return v.params().rotor[0]->params().options.load_form; }

namespace {

TiltrotorTrimResult trim_average(const TiltrotorVehicle& v, const Environment& env, const TiltrotorTrimSpec& s) {
  const TiltrotorParams& p = v.params();
  const int nr = v.rotor_state_size();
  const bool heli = p.heli_gain(s.delta) >= 0.5;
  const bool turn = s.turn_bank != 0.0;
  if (turn && s.airspeed < kMinTurnSpeed) throw InputError("trim: a coordinated turn needs an airspeed of at least 5 m/s");
  const int ctrl[4] = {tr::kCollective, heli ? tr::kLongCyclic : tr::kElevator,
                       heli ? tr::kDiffCollective : tr::kAileron, heli ? tr::kDiffCyclic : tr::kRudder};
  const int na = turn ? 3 : 2;            // attitude unknowns: theta, gamma, [chi]
  const int ic0 = na, ir0 = na + 4, iq = na + 4 + 2 * nr;
  const int nz = iq + 1;
  const int nf = 6 + 2 * nr + 1 + (turn ? 1 : 0);
  InitialCondition ic;
  ic.position_g = Vec3(s.north, s.height, s.east);
  ic.extra.push_back({"delta_nacelle", s.delta});
  const Vec x0 = v.initial_state(ic, env);
  Vec u0 = v.default_input();
  u0(tr::kNacelleCmd) = s.delta;
  if (s.elevator != 0.0) {
    if (!heli)
      throw InputError("trim: a fixed elevator only on the helicopter side (here the elevator is an unknown: nacelle " +
                       std::to_string(rad2deg(s.delta)) + " deg)");
    const auto& rg = p.input_range[tr::kElevator];
    if (s.elevator < rg[0] || s.elevator > rg[1]) throw InputError("trim: the fixed elevator is outside its range");
    u0(tr::kElevator) = s.elevator;
  }
  const double g = env.gravity.at(s.height);
  const double omega_ref = p.speed_schedule(s.delta);
  const double q_scale = std::max(1.0, std::abs(x0(tr::kEngineTorque)));
  if (std::abs(s.climb_rate) > s.airspeed + 1e-12) throw InputError("trim: |climb rate| must not exceed the airspeed");
  const double vh = std::sqrt(std::max(0.0, s.airspeed * s.airspeed - s.climb_rate * s.climb_rate));
  // Turn: omega about the vertical; right bank -> right turn -> psi decreasing (GOST).
  const double turn_rate = turn ? -g * std::tan(s.turn_bank) / s.airspeed : 0.0;

  auto build = [&](const Vec& z, Vec& x, Vec& u) {
    x = x0;
    u = u0;
    EulerAngles e;
    e.theta = z(0);
    e.gamma = z(1);
    e.psi = s.heading;
    RigidBodyState rbs = RigidBodyState::from(x.data());
    rbs.q_gb = quat_normal_from_body(e);
    const Mat3 C_bg = rbs.q_gb.toRotationMatrix().transpose();
    const double track = s.heading + (turn ? z(2) : 0.0);
    const Vec3 v_g(vh * std::cos(track), s.climb_rate, -vh * std::sin(track));
    Vec3 vb = C_bg * v_g;
    if (s.sideslip != 0.0) {
      const double V = vb.norm();
      const double a = std::atan2(-vb.y(), vb.x());
      vb = V * Vec3(std::cos(a) * std::cos(s.sideslip), -std::sin(a) * std::cos(s.sideslip), std::sin(s.sideslip));
    }
    rbs.v_b = vb + C_bg * env.wind_at(0.0, rbs.r_g);
    rbs.omega_b = C_bg * Vec3(0.0, turn_rate, 0.0);
    rbs.to(x.data());
    for (int i = 0; i < 4; ++i) u(ctrl[i]) = z(ic0 + i);
    x.segment(tr::kRotorStart, 2 * nr) = z.segment(ir0, 2 * nr);
    x(tr::kOmega) = omega_ref;
    x(tr::kDelta) = s.delta;
    x(tr::kEngineTorque) = z(iq);
    // Governor in equilibrium: zero speed error, command = integral term = engine torque.
    x(tr::kGovInt) = p.gov_ki > 0 ? z(iq) / p.gov_ki : 0.0;
  };
  Vec xd(x0.size());
  TrimProblem prob;
  prob.unknowns.resize(static_cast<std::size_t>(nz));
  prob.unknowns[0] = {"theta", 0.0, -deg2rad(80), deg2rad(80), kAngleScale};
  prob.unknowns[1] = {"gamma", 0.0, -deg2rad(85), deg2rad(85), kAngleScale};
  if (turn) prob.unknowns[2] = {"track_minus_heading", 0.0, -deg2rad(60), deg2rad(60), kAngleScale};
  // Controls bounded by their ranges: the model clamps each command to its range, so beyond it
  // a control has no effect; the solver holds a control at its limit and reports it as binding.
  for (int i = 0; i < 4; ++i)
    prob.unknowns[static_cast<std::size_t>(ic0 + i)] = {v.inputs()[ctrl[i]].name, 0.0, p.input_range[ctrl[i]][0],
                                                        p.input_range[ctrl[i]][1], kAngleScale};
  for (int i = 0; i < 2 * nr; ++i)
    prob.unknowns[static_cast<std::size_t>(ir0 + i)] = {v.states()[tr::kRotorStart + i].name, 0.0, -1e300, 1e300, kRotorStateScale};
  prob.unknowns[static_cast<std::size_t>(iq)] = {"engine_torque", 0.0, -1e300, 1e300, q_scale};
  for (const char* n : {"dVx/g", "dVy/g", "dVz/g", "domega_x", "domega_y", "domega_z"}) prob.residual_names.push_back(n);
  for (int i = 0; i < 2 * nr; ++i) prob.residual_names.push_back("d " + v.states()[tr::kRotorStart + i].name + "/Omega");
  prob.residual_names.push_back("dOmega/Omega");
  if (turn) prob.residual_names.push_back("beta");
  prob.residual = [&](const Vec& z, Vec& f) {
    Vec x, u;
    build(z, x, u);
    TiltrotorEval e;
    v.evaluate(0.0, x, u, env, e, xd.data());
    f.resize(nf);
    f.segment<3>(0) = xd.segment<3>(rb::kVel) / g;
    f.segment<3>(3) = xd.segment<3>(rb::kOmega);
    for (int i = 0; i < 2 * nr; ++i) f(6 + i) = xd(tr::kRotorStart + i) / omega_ref;
    f(6 + 2 * nr) = xd(tr::kOmega) / omega_ref;
    if (turn) {
      const Vec3 va = RigidBodyState::from(x.data()).v_b - RigidBodyState::from(x.data()).C_bg() * env.wind_at(0.0, ic.position_g);
      f(7 + 2 * nr) = aero_angles(va).beta;
    }
  };

  Vec z = Vec::Zero(nz);
  if (s.initial_z.size() == nz) {
    z = s.initial_z;
  } else {
    z(0) = s.delta > deg2rad(45) ? 0.0 : deg2rad(2.0);
    z(1) = turn ? s.turn_bank : 0.0;
    // Collective guess: inflow angle at 0.7 R plus 3 deg (propeller in axial flow).
    const double v_axial = s.airspeed * std::cos(s.delta);
    z(ic0) = std::atan2(v_axial, 0.7 * omega_ref * p.rotor[0]->params().radius) + deg2rad(3.0);
    z.segment(ir0, 2 * nr) = x0.segment(tr::kRotorStart, 2 * nr);
    z(iq) = x0(tr::kEngineTorque);
  }
  for (int i = 0; i < nz; ++i) prob.unknowns[static_cast<std::size_t>(i)].initial = z(i);
  TrimSettings ts;
  ts.max_iterations = s.max_iterations;
  ts.tolerance = s.tolerance;
  ts.cancel = s.cancel;
  if (s.trace) ts.trace = [&](const TrimIterate& it) { s.trace(it, prob.residual_names); };
  // Symmetric flight (straight, no sideslip, calm air: the aircraft is its own mirror image) is
  // first solved with the lateral unknowns (bank, the two lateral controls) fixed at zero, so the
  // solver cannot wander into an asymmetric local minimum of |r| with lateral controls pinned at
  // their limits; the full problem then polishes the result (normally in 0 iterations).
  const bool symmetric = !turn && s.sideslip == 0.0 && env.wind_g.isZero() && !env.wind_field;
  TrimResult sol;
  if (symmetric) {
    TrimProblem sym = prob;
    for (int i : {1, ic0 + 2, ic0 + 3}) {
      auto& u = sym.unknowns[static_cast<std::size_t>(i)];
      u.initial = u.lower = u.upper = 0.0;
    }
    sol = solve_trim(sym, ts);
    if (sol.converged) {
      for (int i = 0; i < nz; ++i) prob.unknowns[static_cast<std::size_t>(i)].initial = sol.z(i);
      const TrimResult full = solve_trim(prob, ts);
      if (full.converged) {
        const int it = sol.iterations, ev = sol.evaluations;
        sol = full;
        sol.iterations += it;
        sol.evaluations += ev;
      }
    }
  } else {
    sol = solve_trim(prob, ts);
  }

  TiltrotorTrimResult r;
  r.z = sol.z;
  for (const auto& u : prob.unknowns) r.unknown_names.push_back(u.name);
  r.residual = sol.residual_norm;
  r.residuals = sol.residual;
  r.residual_names = prob.residual_names;
  r.iterations = sol.iterations;
  r.evaluations = sol.evaluations;
  r.converged = sol.converged;
  r.turn_rate = turn_rate;
  build(sol.z, r.x, r.u);
  v.evaluate(0.0, r.x, r.u, env, r.eval, nullptr);
  // Limits. Controls: the solver keeps them within their ranges; a control at its limit that
  // |r| pushes against (binding, see TrimResult::binding) in a non-converged solve is the reason
  // there is no trim. Power: the solve is unconstrained in power (the engine torque is free), so
  // a converged trim needing more than the installed power is an equilibrium beyond the limit.
  // Wing stall: a non-converged solve whose closest point has the wing beyond its section's
  // c_l,max angle (the wing cannot give more lift).
  const double stall = wing_stall_angle(p);
  r.wing_stalled = r.eval.wing_alpha_eff_max > stall;
  if (!r.converged) {
    for (int b : sol.binding) {
      if (b < ic0 || b >= ic0 + 4) continue;
      const int c = ctrl[b - ic0];
      const auto& rg = p.input_range[c];
      const bool upper = r.u(c) >= 0.5 * (rg[0] + rg[1]);
      r.control_limited = true;
      r.limits_exceeded.push_back(v.inputs()[c].name + " at its " + (upper ? "max " : "min ") +
                                  fmt(rad2deg(upper ? rg[1] : rg[0]), 1) + " deg and " + (upper ? "more" : "less") +
                                  " needed");
    }
    if (r.wing_stalled)
      r.limits_exceeded.insert(r.limits_exceeded.begin(), "wing stall: the wing beyond its section's c_l,max angle (" +
                                                             fmt(rad2deg(r.eval.wing_alpha_eff_max), 1) + " deg > " +
                                                             fmt(rad2deg(stall), 1) + " deg) cannot carry the load");
  }
  r.power_required = r.eval.rotor[0].power + r.eval.rotor[1].power;
  r.power_available = r.eval.power_available;
  if (r.converged && r.power_required > r.power_available) {
    r.power_exceeded = true;
    r.limits_exceeded.push_back("power required " + fmt(r.power_required / 1e3, 1) + " kW > installed " +
                                fmt(r.power_available / 1e3, 1) + " kW");
  }
  if (!r.converged && !r.wing_stalled && !r.control_limited) {
    // Pitch-control authority: with everything else at the closest point, sweep the pitch
    // control (long cyclic / elevator) over its range; if no value zeroes the pitch
    // acceleration there (e.g. the elevator in hover: no dynamic pressure), name it.
    const int ip = ic0 + 1, kPitchResidual = 5;  // unknown index; residual d omega_z/dt
    const auto& rg = p.input_range[ctrl[1]];
    Vec zl = sol.z, zh = sol.z, fl(nf), fh(nf);
    zl(ip) = rg[0];
    zh(ip) = rg[1];
    prob.residual(zl, fl);
    prob.residual(zh, fh);
    if (fl(kPitchResidual) * fh(kPitchResidual) > 0.0) {
      r.control_limited = true;
      r.limits_exceeded.push_back(v.inputs()[ctrl[1]].name + " over its whole range " + fmt(rad2deg(rg[0]), 1) + ".." +
                                  fmt(rad2deg(rg[1]), 1) + " deg cannot balance the pitch moment (pitch acceleration " +
                                  fmt(std::min(std::abs(fl(kPitchResidual)), std::abs(fh(kPitchResidual))), 3) +
                                  " rad/s^2 at best)");
    }
  }
  r.within_limits = r.converged && r.limits_exceeded.empty();
  std::string lim;
  for (const auto& l : r.limits_exceeded) lim += (lim.empty() ? "" : "; ") + l;
  const std::string how = "(scaled residual " + fmt_sci(r.residual) + " after " + std::to_string(r.iterations) + " iterations)";
  if (r.within_limits) {
    r.status = "ok";
    r.message = "trimmed";
  } else if (r.converged) {
    r.status = "power";
    r.message = "no trim within limits: the equilibrium needs " + lim;
  } else if (r.wing_stalled || r.control_limited) {
    r.status = r.wing_stalled ? "stall" : "controls";
    r.message = "no trim within limits: " + lim + " " + how;
  } else {
    r.status = "solver_failure";
    r.message = "no trim found (solver failure, not a proven limit): " + sol.message + " " + how;
  }
  return r;
}

//! A control limit found by the solver (a binding bound) is confirmed by solving again with
//! every control range widened kRelaxedRangeFactor times about its centre: if that converges,
//! the equilibrium exists only beyond the limit, and the value it needs is reported.
void confirm_control_limit(const TiltrotorVehicle& v, const Environment& env, const TiltrotorTrimSpec& s,
                           TiltrotorTrimResult& r) {
  if (r.status != "controls") return;
  TiltrotorParams wide = v.params();
  for (int i = 0; i < tr::kNacelleCmd; ++i) {
    auto& rg = wide.input_range[i];
    const double c = 0.5 * (rg[0] + rg[1]), h = 0.5 * (rg[1] - rg[0]) * kRelaxedRangeFactor;
    rg = {c - h, c + h};
  }
  const TiltrotorVehicle relaxed(wide);
  TiltrotorTrimSpec c = s;
  c.trace = nullptr;
  c.initial_z = r.z;
  const TiltrotorTrimResult q = trim_average(relaxed, env, c);
  r.iterations += q.iterations;
  r.evaluations += q.evaluations;
  if (!q.converged) {
    r.limit_confirmed = false;
    r.message += "; not confirmed: no equilibrium found with " + fmt(kRelaxedRangeFactor, 0) + "x wider control ranges either";
    return;
  }
  std::string need;
  for (int i = 0; i < tr::kNacelleCmd; ++i) {
    const auto& rg = v.params().input_range[i];
    const double u = q.u(i);
    if (u < rg[0] || u > rg[1])
      need += (need.empty() ? "" : ", ") + v.inputs()[i].name + " " + fmt(rad2deg(u), 2) + " deg " +
              (u > rg[1] ? "> max " + fmt(rad2deg(rg[1]), 1) : "< min " + fmt(rad2deg(rg[0]), 1)) + " deg";
  }
  r.limit_confirmed = !need.empty();
  if (!need.empty()) {
    r.limits_exceeded.push_back("the equilibrium needs " + need);
    r.message += "; confirmed: the equilibrium needs " + need;
  }
}

//! trim_average, and when that fails without a named limit from the built-in guess: continuation
//! in airspeed, trimming at V k / N (k = 1..N, steps of at most kContinuationStep) each from the
//! previous converged point (or the built-in guess while none has converged yet).
TiltrotorTrimResult trim_average_robust(const TiltrotorVehicle& v, const Environment& env, const TiltrotorTrimSpec& s) {
  TiltrotorTrimResult r = trim_average(v, env, s);
  confirm_control_limit(v, env, s, r);
  if (r.status != "solver_failure" || s.initial_z.size() > 0 || s.airspeed <= kContinuationStep) return r;
  const int n = static_cast<int>(std::ceil(s.airspeed / kContinuationStep));
  TiltrotorTrimSpec c = s;
  c.trace = nullptr;
  Vec guess;
  int iterations = r.iterations, evaluations = r.evaluations;
  double from = -1.0;
  for (int k = 1; k < n; ++k) {
    c.airspeed = s.airspeed * k / n;
    c.climb_rate = s.climb_rate * k / n;
    c.initial_z = guess;
    const TiltrotorTrimResult q = trim_average(v, env, c);
    iterations += q.iterations;
    evaluations += q.evaluations;
    if (q.converged) {
      if (guess.size() == 0) from = c.airspeed;
      guess = q.z;
    }
  }
  if (guess.size() == 0) return r;
  c = s;
  c.initial_z = guess;
  TiltrotorTrimResult q = trim_average(v, env, c);
  q.iterations += iterations;
  q.evaluations += evaluations;
  if (q.status == "solver_failure") return r;
  if (q.converged) q.message += " (continuation in airspeed from " + fmt(from, 1) + " m/s)";
  confirm_control_limit(v, env, c, q);
  return q;
}

}  // namespace

TiltrotorTrimResult trim_tiltrotor(const TiltrotorVehicle& v, const Environment& env, const TiltrotorTrimSpec& s) {
  if (load_form_of(v) == LoadForm::revolution_average) return trim_average_robust(v, env, s);
  const TiltrotorVehicle avg(with_load_form(v.params(), LoadForm::revolution_average));
  TiltrotorTrimResult r = trim_average_robust(avg, env, s);
  // Individual blades: blade states from the harmonic solution, then settle (rotor only).
  const int na = avg.rotor_state_size(), nb = v.rotor_state_size();
  Vec x(static_cast<Eigen::Index>(v.states().size()));
  x.head(tr::kRotorStart) = r.x.head(tr::kRotorStart);
  x(tr::kAzimuth) = 0.0;
  const double Omega = x(tr::kOmega);
  for (int i = 0; i < 2; ++i)
    harmonic_to_blades(*avg.params().rotor[i], *v.params().rotor[i], r.x.data() + tr::kRotorStart + i * na, 0.0, Omega,
                       x.data() + tr::kRotorStart + i * nb);
  const int steps_per_rev = static_cast<int>(std::lround(2.0 * kPi / kSettleAzimuthStep));
  const double dt = 2.0 * kPi / Omega / steps_per_rev;
  const Eigen::Index n = x.size();
  Vec k1(n), k2(n), k3(n), k4(n), xt(n), x_rev = x;
  auto f = [&](const Vec& xx, Vec& d) {
    v.derivatives(0.0, xx, r.u, env, d);
    d.head(tr::kAzimuth).setZero();  // rigid body, nacelle, drive train frozen at the trim
  };
  Vec3 acc = Vec3::Zero(), ang = Vec3::Zero();
  const int revs = std::max(2, s.settle_revolutions);
  for (int rev = 0; rev < revs; ++rev) {
    x_rev = x;
    acc.setZero();
    ang.setZero();
    for (int k = 0; k < steps_per_rev; ++k) {
      v.derivatives(0.0, x, r.u, env, k1);
      acc += k1.segment<3>(rb::kVel) / steps_per_rev;  // mean body accelerations over the revolution
      ang += k1.segment<3>(rb::kOmega) / steps_per_rev;
      k1.head(tr::kAzimuth).setZero();
      xt = x + 0.5 * dt * k1;
      f(xt, k2);
      xt = x + 0.5 * dt * k2;
      f(xt, k3);
      xt = x + dt * k3;
      f(xt, k4);
      x += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
  }
  r.periodic_error = (x.segment(tr::kRotorStart, 2 * nb) - x_rev.segment(tr::kRotorStart, 2 * nb)).cwiseAbs().maxCoeff();
  r.mean_accel_b = acc;
  r.mean_ang_accel_b = ang;
  x(tr::kAzimuth) = std::remainder(x(tr::kAzimuth), 2.0 * kPi);
  r.x = x;
  return r;
}

TiltrotorTrimSpec read_trim_spec(const ConfigNode& n, double default_height) {
  n.expect_keys({"speed", "nacelle", "height", "climb_rate", "bank", "heading", "sideslip", "elevator"});
  TiltrotorTrimSpec s;
  s.airspeed = n.has("speed") ? n["speed"].in_range(0.0, 200.0, Dim::velocity) : 0.0;
  s.delta = n.has("nacelle") ? n["nacelle"].in_range(0.0, deg2rad(100.0), Dim::angle) : 0.5 * kPi;
  s.height = n.has("height") ? n["height"].in_range(-500.0, 2e4, Dim::length) : default_height;
  s.climb_rate = n.number_or("climb_rate", 0.0, Dim::velocity);
  if (std::abs(s.climb_rate) > s.airspeed)
    n["climb_rate"].fail("a climb rate not larger in magnitude than the speed (vertical climb: speed = |climb_rate|)");
  s.turn_bank = n.has("bank") ? n["bank"].in_range(-deg2rad(75.0), deg2rad(75.0), Dim::angle) : 0.0;
  if (s.turn_bank != 0.0 && s.airspeed < kMinTurnSpeed) n["bank"].fail("a turn only with a speed of at least 5 m/s");
  s.heading = n.has("heading") ? n["heading"].in_range(-2 * kPi, 2 * kPi, Dim::angle) : 0.0;
  s.sideslip = n.has("sideslip") ? n["sideslip"].in_range(-deg2rad(30.0), deg2rad(30.0), Dim::angle) : 0.0;
  if (s.sideslip != 0.0 && s.turn_bank != 0.0) n["sideslip"].fail("no sideslip in a coordinated turn (bank given)");
  s.elevator = n.has("elevator") ? n["elevator"].in_range(-deg2rad(30.0), deg2rad(30.0), Dim::angle) : 0.0;
  return s;
}

nlohmann::json to_json(const TiltrotorVehicle& v, const TiltrotorTrimResult& r) {
  nlohmann::json j;
  j["converged"] = r.converged;
  j["within_limits"] = r.within_limits;
  j["status"] = r.status;
  if (r.status == "controls") j["limit_confirmed"] = r.limit_confirmed;
  j["wing_stalled"] = r.wing_stalled;
  j["message"] = r.message;
  j["residual_norm"] = r.residual;
  j["iterations"] = r.iterations;
  j["evaluations"] = r.evaluations;
  j["limits_exceeded"] = r.limits_exceeded;
  j["rotor_load_form"] = to_string(load_form_of(v));
  const RigidBodyState s = RigidBodyState::from(r.x.data());
  const EulerAngles e = s.euler();
  const AeroAngles aa = aero_angles(s.v_b);
  j["flight"] = {{"airspeed_m_s", s.v_b.norm()},
                 {"alpha_deg", rad2deg(aa.alpha)},
                 {"beta_deg", rad2deg(aa.beta)},
                 {"theta_deg", rad2deg(e.theta)},
                 {"gamma_deg", rad2deg(e.gamma)},
                 {"psi_deg", rad2deg(e.psi)},
                 {"height_m", s.r_g.y()},
                 {"climb_rate_m_s", (s.q_gb.toRotationMatrix() * s.v_b).y()},
                 {"turn_rate_deg_s", rad2deg(r.turn_rate)},
                 {"nacelle_deg", rad2deg(r.x(tr::kDelta))},
                 {"rotor_speed_rpm", r.x(tr::kOmega) * 60.0 / (2.0 * kPi)}};
  for (int i = 0; i < tr::kNacelleCmd; ++i) j["controls_deg"][v.inputs()[i].name] = rad2deg(r.u(i));
  j["power"] = {{"required_kW", r.power_required / 1e3}, {"available_kW", r.power_available / 1e3},
                {"left_kW", r.eval.rotor[0].power / 1e3}, {"right_kW", r.eval.rotor[1].power / 1e3}};
  j["rotors"] = nlohmann::json::array();
  for (int i = 0; i < 2; ++i)
    j["rotors"].push_back({{"side", i == 0 ? "left" : "right"},
                           {"thrust_N", r.eval.rotor[i].thrust},
                           {"torque_N_m", r.eval.rotor[i].torque},
                           {"a0_deg", rad2deg(r.eval.rotor[i].a0)},
                           {"a1_deg", rad2deg(r.eval.rotor[i].a1)},
                           {"b1_deg", rad2deg(r.eval.rotor[i].b1)},
                           {"lambda_i", r.eval.rotor[i].lambda_i}});
  j["wing"] = {{"cl", r.eval.wing_cl}, {"alpha_eff_max_deg", rad2deg(r.eval.wing_alpha_eff_max)},
               {"lift_N", r.eval.wing.force_b.y()}, {"wash_fraction", r.eval.wash_fraction}};
  if (load_form_of(v) == LoadForm::individual_blades)
    j["periodic"] = {{"periodic_error", r.periodic_error},
                     {"mean_accel_b_m_s2", {r.mean_accel_b.x(), r.mean_accel_b.y(), r.mean_accel_b.z()}},
                     {"mean_ang_accel_b_rad_s2", {r.mean_ang_accel_b.x(), r.mean_ang_accel_b.y(), r.mean_ang_accel_b.z()}}};
  for (Eigen::Index i = 0; i < r.x.size(); ++i) j["state"][v.states()[static_cast<std::size_t>(i)].name] = r.x(i);
  for (std::size_t i = 0; i < r.residual_names.size() && static_cast<Eigen::Index>(i) < r.residuals.size(); ++i)
    j["residuals"][r.residual_names[i]] = r.residuals(static_cast<Eigen::Index>(i));
  for (std::size_t i = 0; i < r.unknown_names.size(); ++i) j["unknowns"][r.unknown_names[i]] = r.z(static_cast<Eigen::Index>(i));
  return j;
}

}  // namespace fdyn
