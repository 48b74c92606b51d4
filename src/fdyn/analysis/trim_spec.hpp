#pragma once
//! Generic trim specification and linearization chart of a vehicle type.
//!
//! Every vehicle type registers one TrimSpecification: it reads the flight conditions it
//! accepts (a mapping such as `{speed: 200 m/s, height: 5 km, climb_rate: 10, bank: 30}`, the
//! same for the command line and a scenario's `initial: {trim: ...}`), chooses its unknowns
//! (attitude, controls, fast states such as flapping, inflow or the engine) and its residuals,
//! solves them with analysis/trim_solver, and names the binding limit when no trim exists.
//! Its linearization chart maps the type's state to a minimal coordinate set (e.g. the attitude
//! quaternion to three Euler angles, ignorable horizontal position dropped), so that the linear
//! model has no spurious zero roots from constraints.
//! `fdyn trim`, `fdyn linearize` and the scenario trim hook talk to this interface only.
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "fdyn/analysis/linearize.hpp"
#include "fdyn/analysis/trim_solver.hpp"
#include "fdyn/env/environment.hpp"
#include "fdyn/io/config.hpp"
#include "fdyn/vehicle/vehicle.hpp"

namespace fdyn {

//! How a trim is asked for (besides the flight conditions).
struct TrimRequest {
  Vec3 position_g = Vec3::Zero();  //!< [m] north/east of the trim; its height is the default height
  std::string load_form;           //!< rotor fidelity override ("" = the file's; rotorcraft only)
  int max_iterations = 100;
  double tolerance = 1e-10;        //!< on the scaled residual norm
  //! Per-iteration trace of the solver (may be empty): the iterate and the residual names.
  std::function<void(const TrimIterate&, const std::vector<std::string>&)> trace;
  //! Set -> the solver stops at its next iteration (a non-converged result). May be null.
  const std::atomic<bool>* cancel = nullptr;
};

//! A trim of any vehicle type.
struct VehicleTrim {
  Vec x, u;                    //!< trimmed state and inputs (SI), for the vehicle passed in
  bool converged = false;      //!< the residuals are zero (to the tolerance)
  bool within_limits = false;  //!< converged and every control/power within its limit
  //! "ok", "controls" (a control or attitude limit binds), "power", "stall", "solver_failure".
  std::string status;
  std::string message;         //!< "trimmed", the binding limit, or why it failed
  double residual_norm = 0.0;  //!< scaled
  int iterations = 0, evaluations = 0;
  nlohmann::json json;         //!< the full record (`fdyn trim --json`)
  std::string text;            //!< the human-readable table (`fdyn trim`)
  std::string summary;         //!< one line on the condition, e.g. "V 200.00 m/s, height 5000.0 m"
  Environment env;             //!< the environment of the trim (the linearization uses it)
  //! The vehicle actually trimmed when the request changed it (e.g. another rotor fidelity);
  //! empty: the vehicle passed in.
  VehiclePtr vehicle;
};

//! A flight-condition mapping from (key, text) pairs as a command line or a binding gives them:
//! a text that is a plain finite number stays a number (the key's default unit), anything else
//! is a string such as "220 km/h" for the type's trim specification to read; empty texts are
//! left out. `origin` names the source in error messages (e.g. "command line").
ConfigNode trim_condition(const std::vector<std::pair<std::string, std::string>>& values, const std::string& origin);

//! Coordinates of a type's linear model and the map to and from its state.
struct LinearizationChart {
  std::vector<Signal> coordinates;
  std::vector<double> typical_scale;  //!< per coordinate (SI), for the modal shares
  std::vector<bool> fast;             //!< coordinates residualized by `--rigid` (fast states)
  //! xi from x.
  std::function<void(const Vec& x, Vec& xi)> to_chart;
  //! x from xi; the states the chart drops are taken from x_ref.
  std::function<void(const Vec& xi, const Vec& x_ref, Vec& x)> to_state;
  //! d xi / dt from x and d x / dt.
  std::function<void(const Vec& x, const Vec& xdot, Vec& xi_dot)> rate;
};

struct LinearizeRequest {
  double relative_step = kCbrtEpsilon;
  bool rigid = false;                //!< residualize the chart's fast coordinates
  std::vector<std::string> outputs;  //!< output names for C, D (empty: none)
};

class TrimSpecification {
 public:
  virtual ~TrimSpecification() = default;
  //! The condition keys the type accepts, e.g. {"speed", "height", "climb_rate", "bank"}.
  virtual std::vector<std::string> condition_keys() const = 0;
  //! Trims `v` (which must be of this type) at the conditions in `condition`. InputError for
  //! bad conditions; a failed or limited trim is a result (converged / within_limits false).
  virtual VehicleTrim trim(const Vehicle& v, const Environment& env, const ConfigNode& condition,
                           const TrimRequest& r) const = 0;
  virtual LinearizationChart chart(const Vehicle& v) const = 0;
  //! Linear model on the chart about a trim (the default: chart_linearize()).
  virtual LinearModel linearize(const Vehicle& v, const VehicleTrim& t, const LinearizeRequest& r) const;
  //! Typical magnitude of each state of a linear model from linearize() (for the modal shares).
  virtual std::vector<double> modal_scales(const Vehicle& v, const LinearModel& lm) const;
  //! The rotor-fidelity options the type accepts for `TrimRequest::load_form` and the one its
  //! linearization needs ("" : none).
  virtual std::string linearization_load_form() const { return ""; }
};

//! The chart of a rigid-body-like state (13 elements of body/rigid_body.hpp first, then any
//! further states): y_g, V_x, V_y, V_z, theta, psi, gamma, omega_x, omega_y, omega_z, then the
//! further states (horizontal position dropped: it does not enter the dynamics in a uniform
//! wind). `fast` marks further states that `--rigid` residualizes.
LinearizationChart rigid_body_chart(const Vehicle& v, const std::vector<bool>& fast_extra = {});
//! A further state of a rigid-body chart: its index in the vehicle state, its typical
//! magnitude (SI, for the modal shares) and whether `--rigid` residualizes it.
struct ChartState {
  int index = 0;
  double typical_scale = 1.0;
  bool fast = false;
};
//! The rigid-body chart with only the listed further states (e.g. without a rotor azimuth).
LinearizationChart rigid_body_chart_with(const Vehicle& v, const std::vector<ChartState>& further);
//! The chart that keeps the listed states as they are.
LinearizationChart subset_chart(const Vehicle& v, const std::vector<int>& keep, std::vector<double> typical_scale = {});

//! Central-difference linearization on a chart: A = d(xi_dot)/d(xi), B = d(xi_dot)/du, and C, D
//! for the requested outputs; with `rigid`, the fast coordinates are residualized
//! (A_r = A_ss - A_sf A_ff^-1 A_fs, same for B, C, D).
LinearModel chart_linearize(const Vehicle& v, const Environment& env, const LinearizationChart& c, const Vec& x,
                            const Vec& u, const LinearizeRequest& r);

}  // namespace fdyn
