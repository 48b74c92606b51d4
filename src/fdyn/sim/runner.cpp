#include "fdyn/sim/runner.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

#include "fdyn/io/errors.hpp"

namespace fdyn {

namespace {
// Relative tolerance for deciding that two event times coincide (avoids sliver steps).
constexpr double kTimeEps = 1e-9;

std::string display_unit(const std::string& si) {
  if (si == "rad") return "deg";
  if (si == "rad/s") return "deg/s";
  return si;
}
double display_factor(const std::string& si) { return (si == "rad" || si == "rad/s") ? kRadToDeg : 1.0; }
}  // namespace

RunResult simulate(const Vehicle& vehicle, const Environment& env, const Vec& x0, const Vec& u0,
                   const std::vector<std::shared_ptr<const Controller>>& controllers, const RunSettings& s,
                   const RunHooks& hooks) {
  const auto wall0 = std::chrono::steady_clock::now();
  RunResult r;
  const std::size_t nx = static_cast<std::size_t>(x0.size());
  const auto& states = vehicle.states();
  const auto& outs = vehicle.outputs();
  const auto& ins = vehicle.inputs();

  // ---- history layout ----------------------------------------------------------------
  History& h = r.history;
  h.columns.push_back({"t", "s", "time"});
  for (const auto& o : outs) h.columns.push_back(o);
  std::vector<std::size_t> ctrl_col;
  for (const auto& c : controllers) {
    ctrl_col.push_back(h.columns.size());
    for (const auto& o : c->outputs()) h.columns.push_back(o);
  }
  std::vector<int> input_cols;  // input index -> column, or -1
  for (const auto& in : ins) {
    if (vehicle.output_index(in.name) >= 0) {
      input_cols.push_back(-1);
      continue;
    }
    input_cols.push_back(static_cast<int>(h.columns.size()));
    h.columns.push_back({in.name, display_unit(in.unit), in.description});
  }
  std::vector<double> row(h.columns.size());
  const int height_col = h.find("y_g");

  Vec x = x0, u = u0, xdot(nx), y(outs.size());
  std::vector<Vec> z(controllers.size());
  std::vector<double> next_sample(controllers.size());
  double t = s.t0;
  const double t_end = s.t0 + s.duration;

  // ---- divergence check -----------------------------------------------------------------
  auto check = [&](double tt, Vec& xx) {
    vehicle.normalize(xx);
    for (std::size_t i = 0; i < nx; ++i) {
      if (!std::isfinite(xx[static_cast<Eigen::Index>(i)])) {
        std::ostringstream os;
        os << "simulation diverged at t = " << tt << " s: state '"
           << (i < states.size() ? states[i].name : std::to_string(i)) << "' became "
           << xx[static_cast<Eigen::Index>(i)];
        throw NumericalError(os.str());
      }
    }
    if (s.stop_outside_sane_range) return;  // checked at the output instants instead
    if (auto msg = vehicle.check_state(tt, xx)) {
      std::ostringstream os;
      os << "simulation left the sane range at t = " << tt << " s: " << *msg;
      throw NumericalError(os.str());
    }
  };
  const InputSchedule* continuous = s.continuous_inputs.get();
  auto record = [&](double tt) {
    if (continuous) continuous->apply(tt, u);
    vehicle.output(tt, x, u, env, y);
    row[0] = tt;
    for (std::size_t i = 0; i < outs.size(); ++i) row[1 + i] = y[static_cast<Eigen::Index>(i)];
    for (std::size_t c = 0; c < controllers.size(); ++c) {
      const auto& co = controllers[c]->outputs();
      if (co.empty()) continue;
      Vec yc(co.size());
      controllers[c]->output(tt, z[c], yc);
      for (std::size_t i = 0; i < co.size(); ++i) row[ctrl_col[c] + i] = yc[static_cast<Eigen::Index>(i)];
    }
    for (std::size_t i = 0; i < ins.size(); ++i)
      if (input_cols[i] >= 0) row[static_cast<std::size_t>(input_cols[i])] = u[static_cast<Eigen::Index>(i)] * display_factor(ins[i].unit);
    for (double v : row)
      if (!std::isfinite(v)) {
        for (std::size_t i = 0; i < row.size(); ++i)
          if (!std::isfinite(row[i])) {
            std::ostringstream os;
            os << "simulation diverged at t = " << tt << " s: output '" << h.columns[i].name << "' is " << row[i];
            throw NumericalError(os.str());
          }
      }
    if (height_col >= 0) {
      const double hgt = row[static_cast<std::size_t>(height_col)];
      if (!env.atmosphere.in_range(hgt)) {
        std::ostringstream os;
        os << "simulation left the atmosphere model's range at t = " << tt << " s: height y_g = " << hgt << " m";
        throw NumericalError(os.str());
      }
    }
    h.append(row.data());
    if (s.record_states) {
      r.states.push_back(x);
      r.inputs.push_back(u);
    }
    if (hooks.progress) hooks.progress(tt);
  };

  check(t, x);
  vehicle.output(t, x, u, env, y);
  for (std::size_t c = 0; c < controllers.size(); ++c) {
    z[c] = controllers[c]->initial_state(t, x, y, u);
    controllers[c]->update(t, x, y, z[c], u);
    next_sample[c] = t + controllers[c]->period();
  }
  record(t);
  double next_output = t + s.output_period;
  long output_index = 1;

  Integrator integ(s.integrator, nx);
  const Vec* u_ptr = &u;
  Vec u_continuous = u;  // the held inputs with the continuous schedule applied at the stage time
  const OdeFunction f = [&](double tt, const Vec& xx, Vec& dx) {
    if (!continuous) return vehicle.derivatives(tt, xx, *u_ptr, env, dx);
    u_continuous = *u_ptr;
    continuous->apply(tt, u_continuous);
    vehicle.derivatives(tt, xx, u_continuous, env, dx);
  };
  auto sane_range_stop = [&](double tt) {
    if (!s.stop_outside_sane_range) return false;
    if (auto msg = vehicle.check_state(tt, x)) {
      r.stop_reason = *msg;
      return true;
    }
    return false;
  };

  while (t < t_end - kTimeEps * std::max(1.0, std::abs(t_end))) {
    double t_next = std::min(t_end, next_output);
    for (double ns : next_sample) t_next = std::min(t_next, ns);
    integ.advance(f, t, t_next, x, check);
    t = t_next;
    const double tol = kTimeEps * std::max(1.0, std::abs(t));
    // Outputs for the controllers due now: the standard columns alone when none needs more.
    bool due = false, full = false;
    for (std::size_t c = 0; c < controllers.size(); ++c)
      if (next_sample[c] <= t + tol) {
        due = true;
        full = full || !controllers[c]->reads_standard_outputs_only();
      }
    if (due) {
      if (full) vehicle.output(t, x, u, env, y);
      else vehicle.standard_output(t, x, u, env, y);
    }
    for (std::size_t c = 0; c < controllers.size(); ++c) {
      if (next_sample[c] <= t + tol) {
        controllers[c]->update(t, x, y, z[c], u);
        // Next sample from the count of periods, so sample times do not drift.
        const double p = controllers[c]->period();
        next_sample[c] = s.t0 + p * std::floor((t - s.t0) / p + 0.5 + 1e-9) + p;
      }
    }
    if (next_output <= t + tol || t >= t_end - tol) {
      record(t);
      ++output_index;
      next_output = s.t0 + static_cast<double>(output_index) * s.output_period;
      if (s.stop_below_height && height_col >= 0 && row[static_cast<std::size_t>(height_col)] < *s.stop_below_height) {
        std::ostringstream os;
        os << "height fell below " << *s.stop_below_height << " m at t = " << t << " s";
        r.stop_reason = os.str();
        break;
      }
      if (sane_range_stop(t)) break;
      if (hooks.cancel && hooks.cancel->load()) {
        r.interrupted = true;
        break;
      }
    }
  }
  r.x_final = x;
  r.u_final = u;
  r.t_final = t;
  r.stats = integ.stats();
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return r;
}

}  // namespace fdyn
