#pragma once
//! Common types of the airframe aerodynamic components (paper 000, eqs. 26-32).
//!
//! Every component is a pure function `loads = f(kinematics, local flow, own controls, params)`:
//! immutable parameters, no state, no allocation. Forces and moments are returned in body axes
//! (GOST: X forward, Y up, Z right wing), moments about the centre of mass.
#include "fdyn/math/types.hpp"

namespace fdyn {

//! Force [N] and moment [N m] in body axes, the moment about the centre of mass.
struct AeroLoads {
  Vec3 force_b = Vec3::Zero();   //!< [N] body axes
  Vec3 moment_b = Vec3::Zero();  //!< [N m] body axes, about the CG
  AeroLoads& operator+=(const AeroLoads& o) {
    force_b += o.force_b;
    moment_b += o.moment_b;
    return *this;
  }
};

//! Rigid-body kinematics of the airframe relative to the air mass (wind removed).
//! Component positions are given in the structural frame (body axes, origin at the datum of
//! the vehicle file); `cg_b` converts them to arms about the centre of mass.
struct AirframeKinematics {
  Vec3 v_air_b = Vec3::Zero();  //!< [m/s] velocity of the CG relative to the air, body axes
  Vec3 omega_b = Vec3::Zero();  //!< [rad/s] body angular velocity
  Vec3 cg_b = Vec3::Zero();     //!< [m] centre of mass in the structural frame
  double density = 1.225;       //!< [kg/m^3] air density
  //! [m/s] velocity relative to the (undisturbed) air of a point at p_b (structural frame).
  Vec3 point_velocity(const Vec3& p_b) const { return v_air_b + omega_b.cross(p_b - cg_b); }
};

//! A rotor slipstream as seen by the airframe (paper 000, Fig. 6): a tube of radius `radius`
//! starting at the hub and travelling along `direction_b` (unit vector, the direction the
//! wake moves relative to the aircraft: the vector sum of the free stream and the induced
//! flow). Inside the tube the air moves with the added velocity `velocity_b`.
//! With `disk_normal_b` set (unit normal of the rotor disk, pointing downstream) the tube is the
//! skewed (elliptic) cylinder of momentum theory in forward flight: a point is in the wake when,
//! followed back along `direction_b`, it crosses the disk plane within `radius` of the hub
//! (Glauert's skewed actuator-disk wake; Leishman, Principles of Helicopter Aerodynamics, 2nd ed.,
//! sec. 2.14 / 10.4). Without it (zero vector) the tube starts in the plane through the hub
//! normal to `direction_b`; that start plane swings with the wake skew and makes a point next
//! to the hub jump in or out of the wake (a discontinuity in the loads), so vehicles should set it.
struct RotorWash {
  Vec3 hub_b = Vec3::Zero();        //!< [m] hub centre, structural frame
  Vec3 direction_b = -Vec3::UnitY();  //!< [-] unit vector of wake travel, body axes
  double radius = 0.0;              //!< [m] slipstream radius at the airframe (contracted)
  Vec3 velocity_b = Vec3::Zero();   //!< [m/s] air velocity added inside the tube (induced flow)
  double blend = 0.1;               //!< [-] edge blending width as a fraction of the radius
  Vec3 disk_normal_b = Vec3::Zero();  //!< [-] unit disk normal pointing downstream (zero: see above)
  //! Weight 0..1 of the wash at point p_b (1 well inside the tube, 0 outside or upstream).
  double weight(const Vec3& p_b) const;
};

}  // namespace fdyn
