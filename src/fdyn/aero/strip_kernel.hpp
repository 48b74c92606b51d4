#pragma once
//! The strip kernel of a lifting surface (surface_loads, aero/lifting_surface.hpp) with a tabulated
//! strip solution: each strip's flow (velocity, rotor wash, angle), its solution, forces and
//! moments, several strips per SIMD vector, summed in four partial sums (kStripPartials); one call
//! takes up to kStripMaxSurfaces surfaces, every surface's flows first, then their solutions. Compiled
//! twice: two lanes with the baseline instruction set (strip_kernel.cpp) and four lanes with AVX2
//! (strip_kernel_avx2.cpp), chosen at run time (math/simd_level.hpp). Both repeat the operations of
//! surface_loads_scalar() in its order, so they are bit-identical to it (unit test). Plain data only
//! here (see math/simd_lanes.hpp for why).
#include <cstdint>

#include "fdyn/math/simd_level.hpp"

namespace fdyn::aero_detail {

inline constexpr int kStripArrayLength = 32;  //!< = kMaxSurfaceStrips, a multiple of every lane count
inline constexpr int kStripMaxWashes = 4;
inline constexpr int kStripMaxControls = 3;
//! The sums over the strips run as four partial sums, strip i adding to partial i mod 4, combined as
//! (p0 + p1) + (p2 + p3): the same additions with two lanes, four lanes or one strip at a time.
inline constexpr int kStripPartials = 4;

//! Per surface, from LiftingSurfaceParams::finalize(): strip points (padded by repeating the last
//! strip) and, per control, the strips it covers (mask: all bits set) with the factor of its angle
//! (the strip's side for antisymmetric controls, else 1).
struct StripArrays {
  double x[kStripArrayLength], y[kStripArrayLength], z[kStripArrayLength];  //!< [m] body axes
  std::int64_t control_mask[kStripMaxControls][kStripArrayLength];
  double control_factor[kStripMaxControls][kStripArrayLength];
};

//! A rotor wash tube with its point-independent terms (RotorWash::weight()).
struct StripWash {
  bool none;    //!< weight 0 everywhere
  bool skewed;  //!< distance along the disk normal (else along the wake direction)
  double hx, hy, hz, dx, dy, dz, nx, ny, nz, edge;
  double inv_c, inv_band;  //!< 1 / skew cosine, 1 / blend band width [1/m]
  double vx, vy, vz;  //!< [m/s] air velocity inside the tube
};

//! One evaluation of one surface.
struct StripKernelInput {
  int strips;
  const StripArrays* arrays;
  double va[3], om[3], cg[3];  //!< air-relative velocity, angular velocity, CG (body axes)
  double xs[3], ys[3], zs[3];  //!< surface axes in body axes
  double alpha_shift;
  int wash_count;
  StripWash wash[kStripMaxWashes];
  int n_controls;
  unsigned active_controls;    //!< bit c: control c has a deflection input
  double control_angle[kStripMaxControls];  //!< [rad] tau delta
  double cxa0, k_profile, inv_piea, alpha0, chord;
  double q_area;  //!< 0.5 rho strip area q_ratio: qS = q_area V^2 [kg/m]
  const double* table;  //!< strip solution nodes: cl, cd_section, cm, alpha_i per node
  int table_last;       //!< number of nodes - 2
  double table_inv_step;
};

struct StripSums {
  double force[3], moment[3];  //!< [N], [N m] body axes, about the CG
  double lift, cl_sum, wash_fraction, max_alpha_eff;
};

//! Surfaces per kernel call (their flows are computed first, then their solutions and sums).
inline constexpr int kStripMaxSurfaces = 4;
//! The kernel of `count` surfaces (1..kStripMaxSurfaces): in[s] gives out[s] (added to it).
using StripKernel = void (*)(const StripKernelInput* in, int count, StripSums* out);
void strip_kernel_baseline(const StripKernelInput* in, int count, StripSums* out);
void strip_kernel_avx2(const StripKernelInput* in, int count, StripSums* out);  //!< only with AVX2
//! The kernel of `level` (the baseline when the CPU lacks it).
StripKernel strip_kernel(SimdLevel level);

}  // namespace fdyn::aero_detail
