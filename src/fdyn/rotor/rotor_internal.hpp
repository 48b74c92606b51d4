#pragma once
//! Types shared by the rotor's translation units (rotor.cpp: evaluate(); rotor_blade.cpp: the blade
//! loads). Private to the rotor component.
#include "fdyn/rotor/blade_kernel.hpp"
#include "fdyn/rotor/rotor.hpp"

namespace fdyn {

//! Plain aggregate without member initializers: the revolution average keeps up to kMaxAzimuth of
//! them on the stack, and default-initialising those arrays cost a 34 kB memset per evaluation.
//! Zero it explicitly where it is accumulated (`BladeResult r{}`).
//! Fields (rotor_detail::BladeSums): ft, fn, fb [N] aero force along e_t, n, b (summed over
//! elements); m_flap [N m] aero moment about the flap hinge (flap-up +); m_lag [N m] sum rho Ft (lag
//! moment about the hinge, along s n); m_rt [N m] sum r dT (eqs. 23-24 form; dT = Fn); q_shaft [N m]
//! sum (e + rho cos beta) (-Ft) (eq. 22 form).
struct RotorModel::BladeResult : rotor_detail::BladeSums {};

struct RotorModel::InflowField {
  double l0 = 0.0, lc = 0.0, ls = 0.0;  //!< induced ratio: l0 + lc rbar cos psi + ls rbar sin psi
  bool bemt = false;
  double lambda_c = 0.0;                //!< for BEMT
  double a = 0.0, alpha0 = 0.0;         //!< lift slope, zero-lift angle (BEMT)
};

}  // namespace fdyn
