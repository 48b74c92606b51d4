#pragma once
//! Rigid-body 6-DOF equations in GOST body axes (paper 000, eq. 2, written in vector form).
//!
//! State layout (13 numbers), reference point = centre of mass:
//!   [0..2]  r_g      [m]    position in normal Earth axes (x north, y up = height, z east)
//!   [3..5]  v_b      [m/s]  inertial velocity in body axes (V_x, V_y, V_z)
//!   [6..9]  q_gb     [-]    attitude quaternion (w, x, y, z), v_g = q_gb * v_b
//!   [10..12] omega_b [rad/s] body angular velocity (omega_x roll, omega_y yaw, omega_z pitch)
//! Equations:
//!   m (dv_b/dt + omega x v_b) = F_b + m g_b,   g_b = C_bg (0, -g, 0)
//!   I domega/dt + dI/dt omega + omega x (I omega) = M_b
//!   dr_g/dt = C_gb v_b,   dq/dt = 0.5 q (x) (0, omega)   (+ a norm-restoring term)
//! Mass, inertia and its rate may vary with time (tilting nacelles); the CG-motion terms of a
//! moving CG are the vehicle's business (it passes the force/moment about the current CG).
#include <array>
#include <string>

#include "fdyn/math/rotation.hpp"
#include "fdyn/math/types.hpp"

namespace fdyn {

namespace rb {
inline constexpr int kPos = 0, kVel = 3, kQuat = 6, kOmega = 10, kSize = 13;
}

struct MassProperties {
  double mass = 1.0;               //!< [kg]
  Mat3 inertia = Mat3::Identity();  //!< [kg m^2] tensor about the CG in body axes (J = [[Ixx,-Ixy,-Ixz],...])
  Mat3 inertia_rate = Mat3::Zero();  //!< [kg m^2/s] dJ/dt
};

//! Builds the inertia tensor from moments and products of inertia (products as defined
//! Ixy = integral of x y dm, so the tensor holds -Ixy off the diagonal, as in paper 000's table).
Mat3 inertia_tensor(double Ixx, double Iyy, double Izz, double Ixy = 0, double Ixz = 0, double Iyz = 0);
//! The mass-property checks every vehicle type applies to its inertia tensor: positive-definite
//! and principal moments satisfying the triangle inequality (largest <= sum of the other two, as
//! for any physical body). Returns "" when it passes, else what was expected (for ConfigNode::fail).
std::string inertia_tensor_problem(const Mat3& J);

//! A view of the 13-element state, with helpers. Does not own the data.
struct RigidBodyState {
  Vec3 r_g;      //!< [m]
  Vec3 v_b;      //!< [m/s]
  Quat q_gb;     //!< normalised
  Vec3 omega_b;  //!< [rad/s]
  static RigidBodyState from(const double* x);
  void to(double* x) const;
  Mat3 C_bg() const { return q_gb.toRotationMatrix().transpose(); }
  EulerAngles euler() const { return euler_from_quat(q_gb); }
};

//! Derivative of the 13-element rigid-body state. F_b, M_b [N, N m] exclude gravity.
//! `g` is the local gravity magnitude [m/s^2]. Writes 13 numbers to xdot.
void rigid_body_derivatives(const double* x, const MassProperties& mp, const Vec3& F_b, const Vec3& M_b,
                            double g, double* xdot);
//! The same from accelerations already solved for (e.g. together with coupled rotor states):
//! specific force F/m [m/s^2] and angular acceleration [rad/s^2], body axes, gravity excluded.
void rigid_body_kinematics(const double* x, const Vec3& specific_force_b, const Vec3& omega_dot_b, double g,
                           double* xdot);

//! Names and units of the 13 state elements.
const std::array<std::pair<const char*, const char*>, rb::kSize>& rigid_body_state_names();

}  // namespace fdyn
