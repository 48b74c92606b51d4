#pragma once
//! Linear model of the tiltrotor about a trim: xi_dot = A xi + B u, y = C xi + D u.
//!
//! State xi (the vehicle state with the ignorable north/east position and the azimuth dropped and
//! the attitude quaternion replaced by the Euler angles, so that no constraint gives a spurious
//! zero root): y_g, V_x, V_y, V_z, theta, psi, gamma, omega_x, omega_y, omega_z, delta_nacelle,
//! rotor_speed, governor_int, engine_torque, rotor states of both rotors (revolution-average form).
//! The chart is analysis/trim_spec's rigid-body chart with these further states; derivatives by
//! central differences with the step rule of analysis/linearize (h_i = relative_step *
//! max(|xi_i|, 1), relative_step = cbrt(eps) by default).
//! `rigid`: the rotor flap/inflow states and the drive train (rotor speed, governor, engine) are
//! residualized (quasi-steady: A_r = A_ss - A_sf A_ff^-1 A_fs, same for B, C, D), leaving the
//! rigid body + nacelle model.
#include <string>
#include <vector>

#include "fdyn/analysis/linearize.hpp"
#include "fdyn/analysis/modes.hpp"
#include "fdyn/analysis/trim_spec.hpp"
#include "fdyn/models/tiltrotor/tiltrotor_trim.hpp"

namespace fdyn {

struct TiltrotorLinearOptions {
  double relative_step = kCbrtEpsilon;
  bool rigid = false;
  std::vector<std::string> outputs;  //!< output names for C, D (empty: none)
};

//! The chart above (typical scales by unit; all further states but the nacelle fast).
LinearizationChart tiltrotor_chart(const TiltrotorVehicle& v);
//! `v` must use revolution-average rotors; (x, u) a trim of it.
LinearModel linearize_tiltrotor(const TiltrotorVehicle& v, const Environment& env, const Vec& x, const Vec& u,
                                const TiltrotorLinearOptions& o = {});

}  // namespace fdyn
