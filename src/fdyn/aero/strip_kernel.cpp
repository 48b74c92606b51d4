//! The strip kernel with the baseline instruction set (two lanes) and the choice by level
//! (strip_kernel.hpp).
#include "fdyn/aero/strip_kernel.hpp"

#include "fdyn/aero/strip_kernel_lanes.hpp"

namespace fdyn::aero_detail {

void strip_kernel_baseline(const StripKernelInput* in, int count, StripSums* out) {
  strip_kernel_lanes<2>(in, count, out);
}

StripKernel strip_kernel(SimdLevel level) {
#if defined(FDYN_HAVE_AVX2_KERNELS)
  if (level != SimdLevel::baseline && simd_level_available(SimdLevel::avx2)) return &strip_kernel_avx2;  // also at avx512
#endif
  (void)level;
  return &strip_kernel_baseline;
}

}  // namespace fdyn::aero_detail
