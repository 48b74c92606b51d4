#include "fdyn/sim/stepper.hpp"

#include <cmath>
#include <sstream>

#include "fdyn/io/errors.hpp"

namespace fdyn {

namespace {
constexpr double kTimeEps = 1e-9;  // relative: two event times closer than this coincide (no sliver steps)
}

Stepper::Stepper(VehiclePtr vehicle, Environment env, std::vector<std::shared_ptr<const Controller>> controllers,
                 IntegratorSettings integrator, std::optional<double> stop_below_height)
    : vehicle_(std::move(vehicle)),
      env_(std::move(env)),
      controllers_(std::move(controllers)),
      settings_(integrator),
      stop_below_height_(stop_below_height),
      integ_(integrator, vehicle_->states().size()) {}

void Stepper::use_run_settings(const RunSettings& s) {
  stop_below_height_ = s.stop_below_height;
  continuous_ = s.continuous_inputs;
  stop_outside_sane_ = s.stop_outside_sane_range;
}

void Stepper::check(double t, Vec& x) const {
  vehicle_->normalize(x);
  const auto& states = vehicle_->states();
  for (Eigen::Index i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i])) {
      std::ostringstream os;
      const auto k = static_cast<std::size_t>(i);
      os << "simulation diverged at t = " << t << " s: state '" << (k < states.size() ? states[k].name : std::to_string(i))
         << "' became " << x[i];
      throw NumericalError(os.str());
    }
  if (stop_outside_sane_) return;  // checked at the ends of the steps instead (as the runner's output instants)
  if (auto msg = vehicle_->check_state(t, x)) {
    std::ostringstream os;
    os << "simulation left the sane range at t = " << t << " s: " << *msg;
    throw NumericalError(os.str());
  }
}

void Stepper::reset(double t0, const Vec& x0, const Vec& u0) {
  const auto nx = static_cast<Eigen::Index>(vehicle_->states().size());
  const auto nu = static_cast<Eigen::Index>(vehicle_->inputs().size());
  if (x0.size() != nx || u0.size() != nu)
    throw InputError("state/input size mismatch: vehicle '" + vehicle_->name() + "' has " + std::to_string(nx) +
                     " states and " + std::to_string(nu) + " inputs, got " + std::to_string(x0.size()) + " and " +
                     std::to_string(u0.size()));
  integ_ = Integrator(settings_, static_cast<std::size_t>(nx));
  f_at_end_valid_ = false;
  t0_ = t_ = t0;
  x_ = x0;
  u_ = u0;
  y_.resize(static_cast<Eigen::Index>(vehicle_->outputs().size()));
  stopped_ = false;
  stop_reason_.clear();
  check(t_, x_);
  vehicle_->output(t_, x_, u_, env_, y_);
  z_.assign(controllers_.size(), Vec());
  next_sample_.assign(controllers_.size(), 0.0);
  for (std::size_t c = 0; c < controllers_.size(); ++c) {
    z_[c] = controllers_[c]->initial_state(t_, x_, y_, u_);
    controllers_[c]->update(t_, x_, y_, z_[c], u_);
    next_sample_[c] = t_ + controllers_[c]->period();
  }
  if (continuous_) continuous_->apply(t_, u_);
  vehicle_->output(t_, x_, u_, env_, y_);
  check_outputs();
}

void Stepper::check_outputs() const {
  const auto& outs = vehicle_->outputs();
  for (Eigen::Index i = 0; i < y_.size(); ++i)
    if (!std::isfinite(y_[i])) {
      std::ostringstream os;
      os << "simulation diverged at t = " << t_ << " s: output '" << outs[static_cast<std::size_t>(i)].name << "' is " << y_[i];
      throw NumericalError(os.str());
    }
  const int h = vehicle_->output_index("y_g");
  if (h >= 0 && !env_.atmosphere.in_range(y_[h])) {
    std::ostringstream os;
    os << "simulation left the atmosphere model's range at t = " << t_ << " s: height y_g = " << y_[h] << " m";
    throw NumericalError(os.str());
  }
}

void Stepper::set_inputs(const Vec& u) {
  if (u.size() != u_.size())
    throw InputError("inputs: expected " + std::to_string(u_.size()) + " values for vehicle '" + vehicle_->name() +
                     "', got " + std::to_string(u.size()));
  u_ = u;
  f_at_end_valid_ = false;
}

bool Stepper::advance_to(double t1) {
  if (stopped_) return false;
  if (!(t1 >= t_)) throw InputError("advance: target time " + std::to_string(t1) + " s is before the current time");
  const Vec* u_ptr = &u_;
  const Vehicle& v = *vehicle_;
  const Environment& env = env_;
  const InputSchedule* continuous = continuous_.get();
  const OdeFunction f = [&](double tt, const Vec& xx, Vec& dx) {
    if (!continuous) return v.derivatives(tt, xx, *u_ptr, env, dx);
    u_continuous_ = *u_ptr;
    continuous->apply(tt, u_continuous_);
    v.derivatives(tt, xx, u_continuous_, env, dx);
  };
  const auto after = [this](double tt, Vec& xx) { check(tt, xx); };
  // The derivative the last call's output evaluation left (at this t_, x_, u_) starts the first step.
  const Vec* f0 = f_at_end_valid_ && !continuous ? &f_at_end_ : nullptr;
  f_at_end_valid_ = false;
  while (t_ < t1 - kTimeEps * std::max(1.0, std::abs(t1))) {
    double t_next = t1;
    for (double ns : next_sample_) t_next = std::min(t_next, ns);
    integ_.advance(f, t_, t_next, x_, after, f0);
    f0 = nullptr;
    t_ = t_next;
    const double tol = kTimeEps * std::max(1.0, std::abs(t_));
    bool due = false, full = false;
    for (std::size_t c = 0; c < controllers_.size(); ++c)
      if (next_sample_[c] <= t_ + tol) {
        due = true;
        full = full || controllers_[c]->output_columns_read() > v.cheap_output_count();
      }
    if (due) {
      if (full) v.output(t_, x_, u_, env_, y_);
      else v.standard_output(t_, x_, u_, env_, y_);
    }
    for (std::size_t c = 0; c < controllers_.size(); ++c)
      if (next_sample_[c] <= t_ + tol) {
        controllers_[c]->update(t_, x_, y_, z_[c], u_);
        const double p = controllers_[c]->period();
        next_sample_[c] = t0_ + p * std::floor((t_ - t0_) / p + 0.5 + 1e-9) + p;
      }
  }
  // The runner's checks at an output instant: finite outputs, height inside the atmosphere
  // model's range, the scenario's stop height, the sane range when it stops the run.
  if (continuous) {
    continuous->apply(t_, u_);
    v.output(t_, x_, u_, env_, y_);
  } else {
    // The outputs, and the next step's first stage (the same (t, x, u)) when it comes with them.
    f_at_end_.resize(x_.size());
    f_at_end_valid_ = v.output_with_derivatives(t_, x_, u_, env_, y_, f_at_end_);
  }
  check_outputs();
  const int h = v.output_index("y_g");
  if (stop_below_height_ && h >= 0 && y_[h] < *stop_below_height_) {
    std::ostringstream os;
    os << "height fell below " << *stop_below_height_ << " m at t = " << t_ << " s";
    stop_reason_ = os.str();
    stopped_ = true;
    return false;
  }
  if (stop_outside_sane_)
    if (auto msg = v.check_state(t_, x_)) {
      stop_reason_ = *msg;
      stopped_ = true;
      return false;
    }
  return true;
}

const Vec& Stepper::outputs() {
  vehicle_->output(t_, x_, u_, env_, y_);
  return y_;
}

Vec Stepper::controller_outputs(std::size_t c) const {
  Vec y(static_cast<Eigen::Index>(controllers_.at(c)->outputs().size()));
  if (y.size() > 0) controllers_[c]->output(t_, z_[c], y);
  return y;
}

}  // namespace fdyn
