#pragma once
//! Steady-flight trim of a `rigid_body` airplane (level flight, climb/descent, steady
//! coordinated turn, steady sideslip) through the generic TrimSpecification.
//!
//! Conditions: speed V (required), height, climb_rate (flight-path, < 0 descent), bank (a
//! coordinated turn at the kinematic rate Omega = g tan(bank) / V about the vertical, right bank
//! -> right turn, psi decreasing in GOST axes; zero sideslip), heading psi, sideslip (straight
//! flight only).
//! Unknowns: alpha, theta, roll gamma, the four controls (throttle or thrust, delta_e, delta_a,
//! delta_r) within the vehicle's control ranges, alpha within its data range, and the engine
//! thrust state when the engine has a lag.
//! Residuals: d v_b/dt / g (3), d omega_b/dt [rad/s^2] (3), (vertical speed - climb_rate) / V,
//! engine d T/dt / T_SL [1/s].
//! No solution within the bounds: the unknowns at a bound that the residual pushes against are
//! named ("delta_e at its lower bound -25 deg").
#include "fdyn/analysis/trim_spec.hpp"

namespace fdyn {

class RigidBodyTrim final : public TrimSpecification {
 public:
  std::vector<std::string> condition_keys() const override;
  VehicleTrim trim(const Vehicle& v, const Environment& env, const ConfigNode& condition,
                   const TrimRequest& r) const override;
  LinearizationChart chart(const Vehicle& v) const override;
};

}  // namespace fdyn
