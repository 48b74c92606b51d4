//! The blade pass with AVX-512: one blade per lane of four, each blade's two element halves side by
//! side in eight lanes (blade_element_sums_paired), compiled with -mavx512f and -ffp-contract=off
//! (no fused multiply-add: bit-identical to the other levels). Called only when the CPU has AVX-512
//! (blade_kernel.cpp). Builds without the flag (other processors) compile nothing here.
#if defined(__AVX512F__)
#include "fdyn/rotor/blade_kernel_lanes.hpp"

namespace fdyn::rotor_detail {

void blade_pass_avx512(const ElementArrays& el, int n_el, const double* grid, const BladePassRotor& rotor,
                       const BladePassBlades& blades, int n_blades, BladePassOut& out) {
  blade_pass_dispatch<4, true>(el, n_el, grid, rotor, blades, n_blades, out);
}

}  // namespace fdyn::rotor_detail
#endif
