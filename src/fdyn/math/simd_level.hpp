#pragma once
//! The instruction-set level of the SIMD kernels (rotor/blade_kernel.hpp, aero/strip_kernel.hpp):
//! each kernel is compiled for the baseline of the target (SSE2 on x86-64) and, on x86-64, a second
//! time for AVX2 in a translation unit of its own (*_avx2.cpp); the wider form is chosen at run time
//! when the CPU has it. All levels give bit-identical results. Pure functions, no state.
namespace fdyn {

enum class SimdLevel { baseline, avx2 };
//! Whether this build has the kernels of `level` and this CPU can run them.
bool simd_level_available(SimdLevel level);
//! The widest available level, unless the environment variable FDYN_SIMD is "baseline".
SimdLevel best_simd_level();
const char* to_string(SimdLevel level);

}  // namespace fdyn
