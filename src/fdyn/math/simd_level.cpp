#include "fdyn/math/simd_level.hpp"

#include <cstdlib>
#include <cstring>
#include <initializer_list>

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
    case SimdLevel::avx512:
#if defined(FDYN_HAVE_AVX512_KERNELS)
      __builtin_cpu_init();
      return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("avx512f");
#else
      return false;
#endif
  }
  return false;
}

SimdLevel best_simd_level() {
  const char* env = std::getenv("FDYN_SIMD");
  SimdLevel cap = SimdLevel::avx512;
  if (env && std::strcmp(env, "baseline") == 0) cap = SimdLevel::baseline;
  if (env && std::strcmp(env, "avx2") == 0) cap = SimdLevel::avx2;
  for (SimdLevel l : {SimdLevel::avx512, SimdLevel::avx2})
    if (static_cast<int>(l) <= static_cast<int>(cap) && simd_level_available(l)) return l;
  return SimdLevel::baseline;
}

const char* to_string(SimdLevel level) {
  switch (level) {
    case SimdLevel::baseline: return "baseline";
    case SimdLevel::avx2: return "avx2";
    case SimdLevel::avx512: return "avx512";
  }
  return "baseline";
}

}  // namespace fdyn
