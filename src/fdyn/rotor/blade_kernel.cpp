//! The blade-element kernel with the baseline instruction set (two lanes) and the run-time choice
//! of the widest available one (blade_kernel.hpp).
#include "fdyn/rotor/blade_kernel.hpp"

#include "fdyn/rotor/blade_kernel_lanes.hpp"

namespace fdyn::rotor_detail {

void blade_kernel_baseline(const ElementArrays& el, int n_el, const double* grid, const BladeKernelInput& in,
                           BladeSums& out) {
  blade_kernel_dispatch<2>(el, n_el, grid, in, out);
}

void blade_pass_baseline(const ElementArrays& el, int n_el, const double* grid, const BladePassRotor& rotor,
                         const BladePassBlades& blades, int n_blades, BladePassOut& out) {
  blade_pass_dispatch<2>(el, n_el, grid, rotor, blades, n_blades, out);
}

BladePass blade_pass(SimdLevel level) {
#if defined(FDYN_HAVE_AVX512_KERNELS)
  if (level == SimdLevel::avx512 && simd_level_available(level)) return &blade_pass_avx512;
#endif
#if defined(FDYN_HAVE_AVX2_KERNELS)
  if (level != SimdLevel::baseline && simd_level_available(SimdLevel::avx2)) return &blade_pass_avx2;
#endif
  (void)level;
  return &blade_pass_baseline;
}

BladeKernel blade_kernel(SimdLevel level) {
#if defined(FDYN_HAVE_AVX2_KERNELS)
  if (level != SimdLevel::baseline && simd_level_available(SimdLevel::avx2)) return &blade_kernel_avx2;
#endif
  (void)level;
  return &blade_kernel_baseline;
}

}  // namespace fdyn::rotor_detail
