#pragma once
//! Steady-flight trim of the tiltrotor on its full nonlinear model, solved with the generic
//! analysis/trim_solver (Levenberg-Marquardt, backtracking line search, central-difference
//! Jacobian).
//!
//! Conditions: airspeed V, flight-path climb rate (descent < 0), nacelle angle delta, height,
//! heading, optional sideslip, and an optional steady coordinated turn at bank gamma_c: the
//! aircraft turns about the vertical at the kinematic rate omega = g tan(gamma_c) / V (right
//! bank -> right turn, i.e. psi decreasing in GOST axes), body rates omega_b = C_bg (0, -omega, 0),
//! zero sideslip. In a turn the Euler bank is an unknown (it comes out close to gamma_c; the
//! difference is the lateral share of thrust/aero side force) and the track angle of the
//! velocity relative to the nose is the unknown that zeroes the sideslip.
//!
//! Unknowns z: pitch theta, bank gamma, [turn: track angle chi], four controls (helicopter
//! side, g_h(delta) >= 0.5: collective, long_cyclic, diff_collective, diff_cyclic; airplane side:
//! collective, elevator, aileron, rudder), the rotor states of both rotors (revolution-average
//! form: harmonic flapping, flap rates and inflow), the engine torque.
//! Residuals (scaled, dimensionless): d v_b/dt / g, d omega_b/dt [rad/s^2], rotor state
//! derivatives / Omega_ref, dOmega/dt / Omega_ref, [turn: sideslip beta, rad]. The rotor speed
//! is on its schedule and the governor integral is set so that the governor's torque command
//! equals the engine torque (so d Q_e/dt = 0 and the governor is in equilibrium).
//! The solve is unconstrained; afterwards the controls and the power are compared with their
//! limits, and a trim needing more is reported as "no trim within limits" naming the limit.
//!
//! Individual-blade rotors: trimmed in the revolution-average form of the same rotor, then the
//! blade states are set from the harmonic flapping (beta_k = b0 + b1c cos psi_k + b1s sin psi_k)
//! and settled to the periodic solution by integrating the rotor states only (rigid body and
//! drive train frozen at the trim) for `settle_revolutions` revolutions at 5 deg azimuth steps
//! (RK4). The periodicity error (state change over the last revolution) and the mean body
//! accelerations over that revolution are reported.
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "fdyn/analysis/trim_solver.hpp"
#include "fdyn/models/tiltrotor/tiltrotor.hpp"

namespace fdyn {

struct TiltrotorTrimSpec {
  double airspeed = 0.0;     //!< [m/s]
  double climb_rate = 0.0;   //!< [m/s] flight-path climb rate (< 0 descent)
  double delta = 0.5 * kPi;  //!< [rad] nacelle angle
  double height = 0.0;       //!< [m]
  double heading = 0.0;      //!< [rad] psi (GOST: positive nose left)
  double north = 0.0, east = 0.0;  //!< [m] position x_g, z_g
  double sideslip = 0.0;     //!< [rad] (0: symmetric flight); not with a turn
  //! [rad] elevator held fixed in a helicopter-side trim (where the cyclic trims pitch): a trim
  //! with part of the pitch moment on the elevator, as the autopilot flies at high speed
  //! (eq. 34 acts in every mode). Airplane side: the elevator is an unknown, this must be 0.
  double elevator = 0.0;
  double turn_bank = 0.0;    //!< [rad] coordinated turn bank (0: straight flight)
  int max_iterations = 80;
  double tolerance = 1e-8;   //!< on the scaled residual norm
  int settle_revolutions = 8;  //!< individual-blade periodic settle
  //! Initial guess (the `z` of a previous result with the same unknowns, e.g. the neighbour
  //! in a trim map); empty = the built-in guess.
  Vec initial_z;
  //! Per-iteration trace of the solver (`fdyn trim --trace`): the iterate and the residual and
  //! unknown names; may be empty.
  std::function<void(const TrimIterate&, const std::vector<std::string>& residual_names)> trace;
  //! Set -> the solver stops at its next iteration (a non-converged result). May be null.
  const std::atomic<bool>* cancel = nullptr;
};

struct TiltrotorTrimResult {
  Vec x, u;                  //!< trimmed state and inputs (SI), for the vehicle passed in
  Vec z;                     //!< the unknowns (average form)
  std::vector<std::string> unknown_names;
  double residual = 0.0;     //!< scaled residual norm (average form)
  Vec residuals;             //!< the scaled residual vector (average form)
  std::vector<std::string> residual_names;
  int iterations = 0;
  int evaluations = 0;
  bool converged = false;    //!< the equations are satisfied (regardless of limits)
  bool within_limits = false;  //!< converged and every control and the power within limits
  bool power_exceeded = false;
  bool control_limited = false;  //!< not converged: a control at its limit binds
  bool wing_stalled = false;     //!< the wing beyond its section's c_l,max angle (at the result)
  //! "ok" (trimmed within limits), "power" (an equilibrium needing more than the installed
  //! power), "stall" (no equilibrium: wing stall), "controls" (no equilibrium: a control limit
  //! binds), "solver_failure" (no equilibrium found and no limit identified).
  std::string status;
  //! status "controls": confirmed by a converged solve with wider control ranges (the
  //! equilibrium exists only beyond the limit); false: the closest point within the limits
  //! has the control at its limit, but no equilibrium was found beyond it either.
  bool limit_confirmed = false;
  std::vector<std::string> limits_exceeded;  //!< e.g. "collective 23.1 deg > max 20 deg"
  std::string message;       //!< "trimmed", which limit binds, or why it failed
  double turn_rate = 0.0;    //!< [rad/s] about the vertical (positive = nose left), 0 straight
  double power_required = 0.0;   //!< [W] both rotors
  double power_available = 0.0;  //!< [W]
  // Individual-blade settle (0 for the average form).
  double periodic_error = 0.0;   //!< max |x_rotor(t) - x_rotor(t - T)|, [rad, rad/s, -]
  Vec3 mean_accel_b = Vec3::Zero();  //!< [m/s^2] mean d v_b/dt over the last revolution
  Vec3 mean_ang_accel_b = Vec3::Zero();  //!< [rad/s^2]
  TiltrotorEval eval;        //!< the evaluation at the trim point (average form)
};

//! Trims any tiltrotor (either rotor fidelity, see above).
TiltrotorTrimResult trim_tiltrotor(const TiltrotorVehicle& v, const Environment& env, const TiltrotorTrimSpec& s);

//! Stall angle of the wing section [rad]: the angle of its maximum c_l (scan 0..30 deg).
double wing_stall_angle(const TiltrotorParams& p);

//! A copy of the vehicle's parameters with both rotors switched to `form`.
TiltrotorParams with_load_form(const TiltrotorParams& p, LoadForm form);
LoadForm load_form_of(const TiltrotorVehicle& v);

//! Reads a trim condition mapping (scenario `initial: {trim: {...}}` and the command line):
//!   speed: 220 km/h   nacelle: 0 (deg)   height: 100 (m)   climb_rate: 0 (m/s)
//!   bank: 0 (deg, coordinated turn)   heading: 0 (deg)   sideslip: 0 (deg)
//!   elevator: 0 (deg, held fixed; helicopter side only)
TiltrotorTrimSpec read_trim_spec(const ConfigNode& n, double default_height);

nlohmann::json to_json(const TiltrotorVehicle& v, const TiltrotorTrimResult& r);

}  // namespace fdyn
