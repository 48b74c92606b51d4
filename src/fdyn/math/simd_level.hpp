#pragma once
//! The instruction-set level of the SIMD kernels (rotor/blade_kernel.hpp, aero/strip_kernel.hpp):
//! each kernel is compiled for the baseline of the target (SSE2 on x86-64) and, on x86-64, again
//! for AVX2 (*_avx2.cpp) and, where it gains from the width, for AVX-512 (*_avx512.cpp), each in a
//! translation unit of its own; the widest form the CPU runs is chosen at run time (a kernel
//! without an AVX-512 form uses its AVX2 one at that level). All levels give bit-identical results.
//! Pure functions, no state.
namespace fdyn {

enum class SimdLevel { baseline, avx2, avx512 };
//! Whether this build has the kernels of `level` and this CPU can run them.
bool simd_level_available(SimdLevel level);
//! The widest available level, capped by the environment variable FDYN_SIMD ("baseline", "avx2"
//! or "avx512") when it is set.
SimdLevel best_simd_level();
const char* to_string(SimdLevel level);

}  // namespace fdyn
