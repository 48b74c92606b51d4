#pragma once
//! The automatic control system of paper 000 for the tiltrotor (vehicle type `tiltrotor`):
//! inner attitude loops (eqs. 33-38), outer speed (eq. 39) and height (eq. 40) loops, heading /
//! bank / turn coordination / climb rate, mode logic helicopter -> transition -> airplane with
//! the nacelle angle moving at the vehicle's 1 deg/s, gains scheduled on the nacelle angle delta
//! and on dynamic pressure, and guidance (timed command segments, waypoint route, coordinated
//! turns, spirals, hover position hold, low-speed climb).
//!
//! Every measured signal passes through the sensor of eq. (42) (Pade delay, tau = 0.03 s) and
//! every effector command through the actuator of eq. (41) (T1 = 0.03 s, T2 = 0.02 s, the
//! vehicle's control ranges as position limits), both discretized at the controller rate.
//!
//! The control law is a pure function `autopilot_law(params, refs, measured, integrators)` so
//! that the design tool (bench/autopilot_design.cpp) linearizes exactly the law that flies.
//! Gains, trim feed-forward tables and limits: data/controllers/tiltrotor_autopilot.yaml.
//! Commands (what to fly): the scenario's `commands:` block, see read_autopilot_commands().
#include <array>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fdyn/control/elements.hpp"
#include "fdyn/control/route_guidance.hpp"
#include "fdyn/math/table.hpp"
#include "fdyn/vehicle/controller.hpp"
#include "fdyn/models/tiltrotor/tiltrotor.hpp"

namespace fdyn {

namespace ap {
//! Measured signals (SI, rad): the law's inputs after the sensors.
inline constexpr int kTheta = 0, kGamma = 1, kPsi = 2, kWx = 3, kWy = 4, kWz = 5, kV = 6, kBeta = 7, kH = 8,
                     kVy = 9, kXn = 10, kZe = 11, kVn = 12, kVe = 13, kDelta = 14, kMeasCount = 15;
//! Integrator states of the law.
inline constexpr int kIntSpeed = 0, kIntClimb = 1, kIntFwd = 2, kIntLat = 3, kIntBank = 4, kIntYaw = 5, kIntPitch = 6,
                     kIntCount = 7;
//! Effector channels = the first seven vehicle inputs (tr::Input).
inline constexpr int kEffCount = 7;
//! Lateral modes.
inline constexpr int kLatHeading = 0, kLatBank = 1, kLatRoute = 2, kLatHover = 3;
//! Gain names (each a table over the nacelle angle).
enum Gain : int {
  kThetaCyc, kQCyc, kThetaElev, kQElev, kIThetaCyc, kIThetaElev,  // pitch, eqs. 33, 34 (+ integral)
  kGamDcol, kPDcol, kGamAil, kPAil, kIGamDcol, kIGamAil,  // roll, eqs. 35, 36 (+ integral)
  kPsiDcyc, kRDcyc, kBetaDcyc, kPsiRud, kRRud, kBetaRud, kIYawDcyc, kIYawRud,  // yaw, eqs. 37, 38
  kHtoVy, kVyCol, kIVyCol, kVyTheta, kIVyTheta,         // height / climb, eq. 40
  kVTheta, kIVTheta, kVCol, kIVCol,                     // speed, eq. 39
  kPosToVel, kVfTheta, kIVfTheta, kVrGam, kIVrGam,      // hover / low-speed velocity hold
  kPsiToGam, kXtrack,                                   // heading -> bank, cross-track -> course
  kHeliWeight,                                          // allocation: 1 helicopter, 0 airplane
  kCycOverflowElev,                                     // cyclic beyond its usable range -> elevator
  kGainCount
};
const char* gain_name(int g);
}  // namespace ap

struct AutopilotParams {
  double period = 0.01;                 //!< [s] controller sample period
  Sensor sensor;                        //!< eq. 42, every measured channel
  std::array<Actuator, ap::kEffCount> actuator;  //!< eq. 41 with the vehicle's ranges
  std::array<Table1D, ap::kGainCount> gain;      //!< over delta [rad]
  std::array<bool, ap::kGainCount> q_scaled{};   //!< multiplied by q_ref / q (aerodynamic surfaces)
  double q_ref = 0.0;                   //!< [Pa] dynamic pressure at which surface gains hold
  double q_scale_max = 4.0;             //!< [-] cap of q_ref / q
  // Trim feed-forward over (delta [rad], airspeed [m/s]) from the trim solver (design tool).
  Table2D trim_theta, trim_collective, trim_long_cyclic, trim_elevator;
  // Limits
  double bank_max = 0.0;                //!< [rad] for heading / route guidance
  double climb_rate_max = 0.0;          //!< [m/s] height loop output limit
  double pitch_cmd_range = 0.0;         //!< [rad] theta_cmd within trim +- this
  double hover_speed_max = 0.0;         //!< [m/s] velocity commands of the position hold
  double low_speed = 0.0;               //!< [m/s] below: velocity mode (hover / low-speed)
  double speed_rate = 0.0;              //!< [m/s^2] rate limit on the commanded airspeed
  double cyclic_margin = 0.0;           //!< [rad] long cyclic kept this far inside its range; the excess goes to the elevator
  //! [m/s^2] rate limits on the commanded forward ground speed (velocity mode) and climb rate;
  //! infinite (a step) when the file omits them
  double velocity_rate = std::numeric_limits<double>::infinity();
  double climb_rate_rate = std::numeric_limits<double>::infinity();
  double integrator_limit[ap::kIntCount] = {};  //!< |xi| bounds (anti-windup)
  double route_switch_bank = 0.0;       //!< [rad] bank used for the waypoint turn anticipation
  double route_settle_time = 0.0;       //!< [s] after a leg starts, before its cross-track is reported
  double gravity = 9.80665;             //!< [m/s^2] turn-coordination / kinematic-turn g
};

//! The law's references for one sample (SI).
struct AutopilotRefs {
  double H = 0.0, Vy_ff = 0.0;          //!< height command and climb-rate feed-forward
  double V = 0.0;                       //!< airspeed command
  double v_fwd = 0.0, v_lat = 0.0;      //!< ground-velocity commands (velocity mode), heading frame
  double a_fwd = 0.0;                   //!< [m/s^2] rate of the shaped v_fwd command (pitch feed-forward -a/g)
  bool velocity_mode = false;           //!< hover / low speed
  int lateral = ap::kLatHeading;
  double gamma = 0.0;                   //!< bank command (bank mode)
  double psi = 0.0;                     //!< heading command: heading mode -> bank; yaw heading hold
  bool heading_yaw = false;             //!< yaw loop holds psi (hover) instead of coordinating
  bool position_hold = false;           //!< velocity commands from the position error (hover)
  double hold_n = 0.0, hold_e = 0.0;    //!< [m] hover hold point
};

//! Pure control law: effector commands u_cmd [7] (rad, before actuators) and the integrator
//! derivatives xi_dot [kIntCount] from measured m [kMeasCount] and integrators xi.
//! `gamma_cmd_out`/`theta_cmd_out` (optional) report the inner-loop references.
void autopilot_law(const AutopilotParams& p, const AutopilotRefs& r, const double* m, const double* xi,
                   double* u_cmd, double* xi_dot, double* theta_cmd_out = nullptr, double* gamma_cmd_out = nullptr);

//! Measured signals from the vehicle state and standard outputs (no sensor dynamics).
void autopilot_measure(const Vec& x, const Vec& y, double* m);

//! One timed change of the commands. Unset fields keep their values.
struct AutopilotSegment {
  double at = 0.0;                      //!< [s]
  std::optional<double> speed, height, climb_rate, bank, heading, nacelle;
  bool heading_hold = false;            //!< heading: hold (the current heading)
  std::optional<bool> hover;            //!< position hold at the current position (true)
  std::optional<double> v_fwd;          //!< [m/s] low-speed ground velocity (velocity mode)
  bool route = false;                   //!< start following the route
};
using AutopilotWaypoint = RouteWaypoint;  //!< values applied when the leg FROM the waypoint starts
struct AutopilotCommands {
  std::optional<double> speed, height, heading, nacelle;  //!< initial (default: the initial state)
  std::vector<AutopilotSegment> segments;
  Route route;                          //!< waypoints, closed; switch_bank set from the controller file
};

AutopilotParams read_autopilot_params(const ConfigNode& n, const TiltrotorVehicle& v);
AutopilotCommands read_autopilot_commands(const ConfigNode& n);

class TiltrotorAutopilot final : public Controller {
 public:
  TiltrotorAutopilot(AutopilotParams p, AutopilotCommands c);
  double period() const override { return p_.period; }
  Vec initial_state(double t0, const Vec& x0, const Vec& y0, const Vec& u0) const override;
  void update(double t, const Vec& x, const Vec& y, Vec& z, Vec& u) const override;
  //! The law measures from the state and the standard airspeed/sideslip columns (autopilot_measure).
  int output_columns_read() const override { return kStandardOutputCount; }
  const std::vector<Signal>& outputs() const override { return outputs_; }
  void output(double t, const Vec& z, Vec& y) const override;
  const AutopilotParams& params() const { return p_; }

 private:
  AutopilotParams p_;
  AutopilotCommands c_;
  DiscreteFilter sensor_f_, act_zoh_;
  std::vector<Signal> outputs_;
};

//! Loads data/controllers/tiltrotor_autopilot.yaml-style files; `commands` is the scenario's block.
std::shared_ptr<const Controller> load_tiltrotor_autopilot(const std::filesystem::path& file, const Vehicle& v,
                                                           const std::optional<ConfigNode>& commands);
//! The same from an already parsed file.
std::shared_ptr<const Controller> load_tiltrotor_autopilot(const ConfigNode& root, const Vehicle& v,
                                                           const std::optional<ConfigNode>& commands);

}  // namespace fdyn
