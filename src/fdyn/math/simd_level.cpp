#include "fdyn/math/simd_level.hpp"

#include <cstdlib>
#include <cstring>

namespace fdyn {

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

}  // namespace fdyn
