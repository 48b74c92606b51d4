#pragma once
//! Elementary nonlinear control elements, the actuator of paper 000 eq. (41) and the sensor of
//! eq. (42). All are immutable parameter objects with their state passed in from outside.
#include <cstdint>
#include <limits>

#include "fdyn/math/transfer_function.hpp"
#include "fdyn/io/config.hpp"

namespace fdyn {

//! Reads {num: [...], den: [...]} (descending powers of s; time constants in s).
TransferFunction read_transfer_function(const ConfigNode& n);
//! Reads a discretization method name: "tustin" or "zoh".
Discretization read_discretization(const ConfigNode& n);


//! Position limit: clamp(u, lo, hi).
double saturate(double u, double lo, double hi);
//! Symmetric dead zone of half-width w about `center`: 0 inside, u - (center +- w) outside.
double dead_zone(double u, double half_width, double center = 0.0);
//! One sample of a rate limiter: the output moves from `previous` toward u by at most
//! rate_up*T (increasing) or rate_down*T (decreasing); rates > 0.
double rate_limit(double u, double previous, double rate_up, double rate_down, double T);

//! A zero-mean, unit-variance Gaussian number that depends only on (seed, stream, index):
//! a counter-based generator (SplitMix64 mixing of the three words, then Box-Muller). It has no
//! state, so a controller whose state is an external vector stays a pure function; the sample
//! index is part of that state. Same arguments -> bit-identical value.
double counter_gaussian(std::uint64_t seed, std::uint64_t stream, std::uint64_t index);

// ---- actuator, paper 000 eq. (41) ---------------------------------------------------------

//! Paper 000 eq. (41): "modern electro-hydraulic actuators": T1 = 0.03 s, T2 = 0.02 s.
inline constexpr double kPaperActuatorT1 = 0.03;  //!< [s] paper 000, text after eq. (41)
inline constexpr double kPaperActuatorT2 = 0.02;  //!< [s] paper 000, text after eq. (41)

//! Second-order actuator T1 T2 x'' + T1 x' + x = u_eff with position limits [min, max], a rate
//! limit |x'| <= rate_max and an optional dead zone on the error (u - x): u_eff = x +
//! dead_zone(u - x). Units are those of the command (rad for a surface, or display units when
//! used inside a block diagram). State: {position, rate}.
struct Actuator {
  double T1 = kPaperActuatorT1;  //!< [s]
  double T2 = kPaperActuatorT2;  //!< [s]
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  double rate_max = std::numeric_limits<double>::infinity();  //!< [unit/s]
  double dead_zone = 0.0;  //!< half-width on the error, [unit]
  static constexpr int kStates = 2;

  //! Throws std::invalid_argument for T1, T2 <= 0, min >= max, rate_max <= 0, dead_zone < 0.
  void validate() const;
  //! Continuous-time model for a vehicle ODE: xdot = f(x, u). x = {position, rate}. At a limit
  //! the state does not move further outward (the limits are invariant); call clamp() after
  //! each integrator step to remove the overshoot of a finite step.
  void derivatives(const double* x, double u, double* xdot) const;
  //! Projects the state back inside the limits.
  void clamp(double* x) const;
  //! Discrete use at period T: exact ZOH of the linear part over T, then the rate limit
  //! (|Δposition| <= rate_max T, |rate| <= rate_max) and the position limits. Returns the new
  //! position. `zoh` must be make_zoh(T).
  double step(const DiscreteFilter& zoh, double u, double* x) const;
  //! The ZOH-discretized linear part in the {position, rate} coordinates.
  DiscreteFilter make_zoh(double T) const;
  //! Steady state for a constant command u: {clamp(u), 0}.
  void set_steady(double u, double* x) const;
};

//! Reads {T1:, T2:, min:, max:, rate_max:, dead_zone:} (times in s; limits in `unit_dim`, rate
//! in unit_dim per second: for Dim::angle, min/max in deg and rate_max in deg/s, stored in rad).
//! All optional; T1/T2 default to the paper's values.
Actuator read_actuator(const ConfigNode& n, Dim unit_dim);

// ---- sensor, paper 000 eq. (42) -------------------------------------------------------------

//! Paper 000 eq. (42): sensor delay tau = 0.03 s.
inline constexpr double kPaperSensorDelay = 0.03;  //!< [s] paper 000, text after eq. (42)

//! Measured = Pade_n(e^{-tau s}) * true + bias + noise_sigma * N(0, 1) per sample.
struct Sensor {
  double delay = kPaperSensorDelay;  //!< [s] tau
  int pade_order = 1;                //!< 1 or 2 (0: no delay)
  double bias = 0.0;
  double noise_sigma = 0.0;          //!< standard deviation per sample
  std::uint64_t seed = 0;
  std::uint64_t stream = 0;          //!< distinguishes the sensors sharing a seed
  void validate() const;
  TransferFunction delay_tf() const;  //!< W_d(s) (1 for pade_order 0 or delay 0)
  //! One sample with index k: filter state x (size of the filter), returns the measurement.
  double step(const DiscreteFilter& f, double u, std::uint64_t k, double* x) const;
};

//! Reads {delay:, pade_order:, bias:, noise_sigma:, seed:} (bias/noise in `unit_dim`).
Sensor read_sensor(const ConfigNode& n, Dim unit_dim);

}  // namespace fdyn
