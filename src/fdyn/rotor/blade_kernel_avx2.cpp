//! The blade-element kernel with four lanes, compiled with -mavx2 (and without -mfma, so no fused
//! multiply-add: bit-identical to the baseline). Called only when the CPU has AVX2
//! (blade_kernel.cpp). Builds without the flag (other processors) compile nothing here.
#if defined(__AVX2__)
#include "fdyn/rotor/blade_kernel_lanes.hpp"

namespace fdyn::rotor_detail {

void blade_kernel_avx2(const ElementArrays& el, int n_el, const double* grid, const BladeKernelInput& in,
                       BladeSums& out) {
  blade_kernel_dispatch<4>(el, n_el, grid, in, out);
}

void blade_pass_avx2(const ElementArrays& el, int n_el, const double* grid, const BladePassRotor& rotor,
                     const BladePassBlades& blades, int n_blades, BladePassOut& out) {
  blade_pass_dispatch<4>(el, n_el, grid, rotor, blades, n_blades, out);
}

}  // namespace fdyn::rotor_detail
#endif
