//! The strip kernel with four lanes, compiled with -mavx2 (without -mfma: bit-identical to the
//! baseline). Called only when the CPU has AVX2 (strip_kernel.cpp). Builds without the flag compile
//! nothing here.
#if defined(__AVX2__)
#include "fdyn/aero/strip_kernel_lanes.hpp"

namespace fdyn::aero_detail {

void strip_kernel_avx2(const StripKernelInput* in, int count, StripSums* out) { strip_kernel_lanes<4>(in, count, out); }

}  // namespace fdyn::aero_detail
#endif
