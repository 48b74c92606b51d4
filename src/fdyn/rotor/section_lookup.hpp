#pragma once
//! Inner-loop helpers of the blade-element rotor (rotor.cpp): an inlined airfoil lookup on a uniform
//! alpha grid (the fast atan2 it uses is in math/fast_trig.hpp). Both are immutable after construction (thread-safe) and never
//! allocate.
#include <array>
#include <cmath>
#include <cstdint>

#include "fdyn/aero/airfoil.hpp"
#include "fdyn/math/fast_trig.hpp"
#include "fdyn/math/types.hpp"
#include "fdyn/rotor/blade_kernel.hpp"

namespace fdyn::rotor_detail {

using fdyn::atan2_fast;  // math/fast_trig.hpp

// kWrapLimit: rotor/blade_kernel.hpp.
//! Wraps an angle [rad] into [-pi, pi) by adding multiples of 2 pi; NaN for inf or NaN.
inline double wrap_pi(double a) {
  if (!(std::abs(a) <= kWrapLimit)) {
    a = std::remainder(a, 2.0 * kPi);  // [-pi, pi]; NaN for non-finite a
    return a >= kPi ? a - 2.0 * kPi : a;
  }
  while (a >= kPi) a -= 2.0 * kPi;
  while (a < -kPi) a += 2.0 * kPi;
  return a;
}

//! Copy of an airfoil's cl(alpha), cd(alpha) on a uniform 0.25-deg grid over [-180, 180] deg, built
//! once from the airfoil itself, evaluated inline (no virtual call, O(1) index). A grid cell is used only
//! where linear interpolation on the grid reproduces the airfoil to 1e-10 (checked at interior points
//! when built): this holds exactly for tables whose breakpoints lie on the grid (all shipped tables use
//! whole degrees) and for the linear model between its corners. Elsewhere (cells with a kink or a
//! curved polar) and for Mach-dependent airfoils the evaluation falls back to Airfoil::coefficients().
class SectionLookup {
 public:
  static constexpr int kCells = kGridCells;  //!< 360 deg / 0.25 deg (blade_kernel.hpp)
  static constexpr double kStep = 2.0 * kPi / kCells;

  void build(const Airfoil& af) {
    // Mach independence: the grid holds one Mach number; compare the table at M = 0 with higher M.
    static constexpr double kMachProbe[3] = {0.3, 0.6, 0.9};
    active_ = true;
    for (int i = 0; i <= kCells; ++i) {
      const double a = -kPi + i * kStep;
      const SectionCoefficients c = af.coefficients(a, 0.0);
      node_[2 * i] = c.cl;
      node_[2 * i + 1] = c.cd;
      for (double m : kMachProbe) {
        const SectionCoefficients cm = af.coefficients(a, m);
        if (cm.cl != c.cl || cm.cd != c.cd) active_ = false;
      }
    }
    static constexpr double kProbe[3] = {0.21, 0.5, 0.83};
    static constexpr double kTol = 1e-10;
    for (int i = 0; i < kCells; ++i) {
      bool ok = true;
      for (double t : kProbe) {
        const SectionCoefficients c = af.coefficients(-kPi + (i + t) * kStep, 0.0);
        const double cl = node_[2 * i] + t * (node_[2 * i + 2] - node_[2 * i]);
        const double cd = node_[2 * i + 1] + t * (node_[2 * i + 3] - node_[2 * i + 1]);
        if (!(std::abs(cl - c.cl) <= kTol && std::abs(cd - c.cd) <= kTol)) ok = false;
      }
      exact_[i] = ok ? 1 : 0;
    }
    all_exact_ = active_;
    for (auto e : exact_) all_exact_ = all_exact_ && e;
  }
  bool active() const { return active_; }
  //! Every cell is served from the grid (then the element kernels' grid lookup applies everywhere).
  bool all_exact() const { return all_exact_; }

  //! The grid nodes, cl and cd interleaved (2 (kCells + 1) values), for the SIMD element kernel.
  const double* grid_nodes() const { return node_.data(); }
  //! Fraction of the grid cells served from the grid (diagnostics/tests).
  double exact_fraction() const {
    int n = 0;
    for (auto e : exact_) n += e;
    return active_ ? static_cast<double>(n) / kCells : 0.0;
  }

  //! cl, cd at alpha [rad] (any value) and Mach number mach (used by the fallback only).
  void eval(const Airfoil& af, double alpha, double mach, double& cl, double& cd) const {
    if (active_) {
      const double a = wrap_pi(alpha);
      const double u = (a + kPi) * (1.0 / kStep);
      const int i = cell_of(u);
      if (all_exact_ || exact_[i]) {
        const double t = u - i;
        const double* n = &node_[2 * i];
        cl = n[0] + t * (n[2] - n[0]);
        cd = n[1] + t * (n[3] - n[1]);
        return;
      }
    }
    const SectionCoefficients c = af.coefficients(alpha, mach);
    cl = c.cl;
    cd = c.cd;
  }

 private:
  //! Grid cell of the grid coordinate u, clamped to the grid; cell 0 for NaN (the interpolation
  //! then gives NaN), never a conversion of a NaN or out-of-range double to int.
  static int cell_of(double u) {
    if (!(u >= 0.0)) return 0;
    return u < kCells ? static_cast<int>(u) : kCells - 1;
  }

  std::array<double, 2 * (kCells + 1)> node_{};  // cl, cd interleaved at the grid nodes
  std::array<std::uint8_t, kCells> exact_{};
  bool active_ = false;
  bool all_exact_ = false;  //!< every cell exact: skips the per-cell flag
};

}  // namespace fdyn::rotor_detail
