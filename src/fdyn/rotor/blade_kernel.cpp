//! The blade-element kernel with the baseline instruction set (two lanes) and the run-time choice
//! of the widest available one (blade_kernel.hpp).
#include "fdyn/rotor/blade_kernel.hpp"

#include <cstdlib>
#include <cstring>

#include "fdyn/rotor/blade_kernel_lanes.hpp"

namespace fdyn::rotor_detail {

void blade_kernel_baseline(const ElementArrays& el, int n_el, const double* grid, const BladeKernelInput& in,
                           BladeSums& out) {
  blade_kernel_dispatch<2>(el, n_el, grid, in, out);
}

bool simd_level_available(SimdLevel level) {
  switch (level) {
    case SimdLevel::baseline: return true;
    case SimdLevel::avx2:
#if defined(FDYN_HAVE_AVX2_KERNELS)
      __builtin_cpu_init();
      return __builtin_cpu_supports("avx2");
#else
      return false;
#endif
  }
  return false;
}

SimdLevel best_simd_level() {
  const char* env = std::getenv("FDYN_SIMD");
  if (env && std::strcmp(env, "baseline") == 0) return SimdLevel::baseline;
  return simd_level_available(SimdLevel::avx2) ? SimdLevel::avx2 : SimdLevel::baseline;
}

const char* to_string(SimdLevel level) { return level == SimdLevel::avx2 ? "avx2" : "baseline"; }

BladeKernel blade_kernel(SimdLevel level) {
#if defined(FDYN_HAVE_AVX2_KERNELS)
  if (level == SimdLevel::avx2 && simd_level_available(level)) return &blade_kernel_avx2;
#endif
  (void)level;
  return &blade_kernel_baseline;
}

}  // namespace fdyn::rotor_detail
