#pragma once
//! The blade-element kernel of the rotor (RotorModel::blade_loads, exact-angle theory with the
//! airfoil's 0.25-deg grid): the elements of one blade, several per SIMD vector, and the seven blade
//! sums in element order; or the blades of a rotor, one per lane (an individual-blade rotor
//! evaluation: no sums across lanes). Compiled twice: two lanes with the baseline instruction set
//! (blade_kernel.cpp) and four lanes with AVX2 (blade_kernel_avx2.cpp, its own compiler flag), the
//! wider one chosen at run time when the CPU has it. Both repeat the scalar operations in the
//! scalar order and sum in element order, so they are bit-identical (unit test). Plain data only
//! here: the AVX2 translation unit includes nothing that could give it an inline function of
//! external linkage.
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

//! Several blades at once, one blade per lane (in[b], out[b] for b < n_blades): element by element,
//! each lane summing in element order. Per blade these are the operations of BladeKernel in the
//! same order, so the same results; the element constants are shared by the lanes and nothing is
//! padded or reduced across lanes.
using BladesKernel = void (*)(const ElementArrays& el, int n_el, const double* grid, const BladeKernelInput* in,
                              int n_blades, BladeSums* out);
void blades_kernel_baseline(const ElementArrays& el, int n_el, const double* grid, const BladeKernelInput* in,
                            int n_blades, BladeSums* out);
void blades_kernel_avx2(const ElementArrays& el, int n_el, const double* grid, const BladeKernelInput* in,
                        int n_blades, BladeSums* out);

using fdyn::SimdLevel;
using fdyn::simd_level_available;
//! The kernels of `level` (the baseline when the CPU lacks it).
BladeKernel blade_kernel(SimdLevel level);
BladesKernel blades_kernel(SimdLevel level);

}  // namespace fdyn::rotor_detail
