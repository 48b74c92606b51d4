#pragma once
//! The blade-element kernel of the rotor (RotorModel::blade_loads, exact-angle theory with the
//! airfoil's 0.25-deg grid): the elements of one blade, several per SIMD vector, and the seven blade
//! sums (element_half below); or the blade pass of an individual-blade rotor evaluation, one blade per
//! lane (no sums across blades). Compiled for the baseline instruction set (two lanes,
//! blade_kernel.cpp), for AVX2 (four lanes, blade_kernel_avx2.cpp) and, the blade pass only, for
//! AVX-512 (each blade's two element halves in eight lanes, blade_kernel_avx512.cpp), each file with
//! its own compiler flag; the widest form the CPU has is chosen at run time. All repeat the scalar
//! operations in the scalar order, so they are bit-identical (unit tests). Plain data only here:
//! the wide translation units include nothing that could give them an inline function of external
//! linkage.
#include <numbers>

#include "fdyn/math/simd_level.hpp"

namespace fdyn::rotor_detail {

//! Per-element constants as structure of arrays, padded to kPaddedElements (a multiple of every
//! lane count; padding lanes repeat the last element with zero chord and are never summed).
inline constexpr int kPaddedElements = 64;
struct ElementArrays {
  double r[kPaddedElements];         //!< [m] radial station
  double rho[kPaddedElements];       //!< [m] r - e
  double rbar[kPaddedElements];      //!< r / R
  double half_c_w[kPaddedElements];  //!< [m^2] 0.5 chord x quadrature weight
  double twist[kPaddedElements];     //!< [rad] twist(r) - twist(0.7 R)
};

//! The airfoil grid of SectionLookup: cl, cd interleaved at kGridCells + 1 nodes over [-pi, pi].
inline constexpr int kGridCells = 1440;  //!< 360 deg / 0.25 deg
//! Largest |angle| [rad] that the section lookups wrap by repeated 2 pi steps (bit-compatible with
//! the angles of normal states). Larger angles occur (the small-angle theory's UP/UT near reverse
//! flow, a diverged flap state through the pitch-flap coupling): those are reduced by
//! std::remainder in one step instead of looping; a non-finite angle gives NaN.
inline constexpr double kWrapLimit = 64.0 * std::numbers::pi;

//! The blade sums add the first element_half(n) elements and the others separately, each in element
//! order, then the two halves (so that a kernel may run both halves side by side in its lanes).
//! Internal linkage, as everything the kernels' translation units share.
namespace {
constexpr int element_half(int n_el) { return (n_el + 1) / 2; }
}  // namespace

//! One blade's terms that do not depend on the element (see RotorModel::blade_loads).
struct BladeKernelInput {
  double T0, T1;    //!< [m/s, 1/s] tangential velocity U_T = T0 + T1 rho
  double P0, P1;    //!< [m/s, 1/s] normal velocity U_P = P0 + P1 rho + v_i cos beta
  double R0;        //!< [m/s] radial velocity (radial drag)
  double theta_b;   //!< [rad] blade pitch without twist
  double cb, sb;    //!< cos, sin of the flap angle
  double e;         //!< [m] hinge offset
  double l0, grad;  //!< induced ratio l0 + grad rbar
  double kind;      //!< [m/s] induced factor x tip speed
  double rho_air;   //!< [kg/m^3]
  bool radial_drag;
};

//! The blade sums (fields in the order of RotorModel's BladeResult).
struct BladeSums {
  double ft, fn, fb;  //!< [N] force along e_t, n, b
  double m_flap;      //!< [N m] moment about the flap hinge
  double m_lag;       //!< [N m] sum rho Ft
  double m_rt;        //!< [N m] sum r Fn
  double q_shaft;     //!< [N m] sum (e + rho cos beta) (-Ft)
};

using BladeKernel = void (*)(const ElementArrays& el, int n_el, const double* grid, const BladeKernelInput& in,
                             BladeSums& out);

//! Two lanes, baseline instruction set (SSE2 on x86-64).
void blade_kernel_baseline(const ElementArrays& el, int n_el, const double* grid, const BladeKernelInput& in,
                           BladeSums& out);
//! Four lanes, AVX2 (only call when simd_level_available(SimdLevel::avx2)).
void blade_kernel_avx2(const ElementArrays& el, int n_el, const double* grid, const BladeKernelInput& in,
                       BladeSums& out);

//! The blade pass of an individual-blade rotor evaluation, one blade per lane: the blades' kernel
//! inputs (RotorModel::blade_input), the elements (each lane summed in element order), the flap
//! acceleration and the blade's terms of the hub loads (RotorModel::evaluate) and, when asked, its
//! acceleration response (RotorModel::accel_blade); per lane the operations of those scalar forms
//! in their order.
inline constexpr int kPassBlades = 8;  //!< blades per pass (arrays padded to it)
//! The rotor's terms, the same for every blade (names as in the scalar forms).
struct BladePassRotor {
  // Kernel inputs: sense s, hinge offset e; -w_x, s w_z, w_x, w_y of the shaft rate; V_x, V_y and
  // s V_z of the hub velocity; (s e) w_y, W e, s e, -s; the controls and the inflow field.
  double s, e, neg_wx, s_wz, wx, wy, Vx, Vy, s_Vz, se_wy, W_e, s_e, neg_s, W;
  double collective, cyclic_cos, cyclic_sin, k_delta3, l0, lc, ls, kind, rho_air;
  bool radial_drag;
  // Flap equation: -wd_sx, wd_z, -w2_sx, w2_z of the shaft-motion forcing, the hub specific force
  // (f_x, s f_z, f_y), flap spring and its reference angle, S_beta, I_beta_a, I_beta, the
  // centrifugal terms cf_s, cf_i; hub loads: int m r dr, cr_m, cr_s, -e.
  double neg_wd_sx, wd_z, neg_w2_sx, w2_z, fx, s_fz, fy, flap_spring, precone, s_beta, i_beta_a, i_beta, cf_s, cf_i;
  double sa_axis, cr_m, cr_s, neg_e;
  // Acceleration response (accel): -I_beta_a/I_beta, -S_beta/I_beta, c1, -c2.
  bool accel;
  double neg_ka, neg_ks, c1, neg_c2;
};
//! Each blade's azimuth and flap cosines and sines, flap angle and rate.
struct BladePassBlades {
  double cp[kPassBlades], sp[kPassBlades], cb[kPassBlades], sb[kPassBlades], beta[kPassBlades], beta_dot[kPassBlades];
};
//! Per blade: the flap acceleration, its terms of the hub force and moment (shaft axes), of the
//! aerodynamic thrust, of the two hub moment sums m_c, m_s and of the torque; the acceleration
//! response's flap row and rank-one factors u, g.
struct BladePassOut {
  double beta_ddot[kPassBlades];
  double force[3][kPassBlades], moment[3][kPassBlades];
  double thrust_aero[kPassBlades], m_c[kPassBlades], m_s[kPassBlades], torque[kPassBlades];
  double flap[6][kPassBlades], u[6][kPassBlades], g[6][kPassBlades];
};
using BladePass = void (*)(const ElementArrays& el, int n_el, const double* grid, const BladePassRotor& rotor,
                           const BladePassBlades& blades, int n_blades, BladePassOut& out);
void blade_pass_baseline(const ElementArrays& el, int n_el, const double* grid, const BladePassRotor& rotor,
                         const BladePassBlades& blades, int n_blades, BladePassOut& out);
void blade_pass_avx2(const ElementArrays& el, int n_el, const double* grid, const BladePassRotor& rotor,
                     const BladePassBlades& blades, int n_blades, BladePassOut& out);
//! Only call when simd_level_available(SimdLevel::avx512): the elements of each blade's two halves in
//! eight lanes (four blades at a time).
void blade_pass_avx512(const ElementArrays& el, int n_el, const double* grid, const BladePassRotor& rotor,
                       const BladePassBlades& blades, int n_blades, BladePassOut& out);

using fdyn::SimdLevel;
using fdyn::simd_level_available;
//! The kernels of `level` (the baseline when the CPU lacks it).
BladeKernel blade_kernel(SimdLevel level);
BladePass blade_pass(SimdLevel level);

}  // namespace fdyn::rotor_detail
