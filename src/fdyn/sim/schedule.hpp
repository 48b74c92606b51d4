#pragma once
//! Open-loop input schedules u(t) from a scenario's `inputs:` block, as a Controller.
//!   inputs:
//!     thrust: 1200                                # constant, in the input's file unit
//!     delta_e: {t: [0, 1, 2], value: [0, -5, 0]}  # piecewise linear in time (deg for angles)
//!     delta_r: {t: [0, 5], value: [0, 2], interpolation: hold}   # steps (zero-order hold)
//!   input_rate: 100   # [Hz] how often the schedule is sampled (default 100 Hz)
#include "fdyn/io/config.hpp"
#include "fdyn/vehicle/controller.hpp"

namespace fdyn {

struct ScheduledInput {
  int index = -1;             //!< vehicle input index
  std::vector<double> t, v;   //!< [s], SI
  bool hold = false;          //!< zero-order hold between points instead of linear
  double at(double time) const;
};

class InputSchedule final : public Controller {
 public:
  InputSchedule(std::vector<ScheduledInput> inputs, double period) : inputs_(std::move(inputs)), period_(period) {}
  double period() const override { return period_; }
  Vec initial_state(double, const Vec&, const Vec&, const Vec&) const override { return Vec(0); }
  void update(double t, const Vec& x, const Vec& y, Vec& z, Vec& u) const override;
  const std::vector<Signal>& outputs() const override { return none_; }
  void output(double, const Vec&, Vec&) const override {}
  //! Applies the schedule at time t (used for the initial inputs too).
  void apply(double t, Vec& u) const;
  bool empty() const { return inputs_.empty(); }

 private:
  std::vector<ScheduledInput> inputs_;
  double period_;
  std::vector<Signal> none_;
};

//! File dimension of a vehicle input from its SI unit string ("rad" -> angle in degrees, ...).
Dim dim_of_unit(const std::string& si_unit);
//! Reads the `inputs:` block against the vehicle's input names.
//! `about: initial` in an entry makes its values increments on the initial input `u_initial`
//! (e.g. a doublet about the trim elevator of a scenario that starts from a trim).
std::vector<ScheduledInput> read_input_schedule(const ConfigNode& n, const Vehicle& v, const Vec& u_initial = {});

}  // namespace fdyn
