# The library, one static target per layer (docs/architecture.md). Each layer lists the layers
# it may use; a layer's sources compile against an include root (build/layers/<layer>/) that
# holds only the headers of the layer itself and of the layers below it (symbolic links into
# src/fdyn/), so an include of a higher layer's header fails to compile.
#
# Order (bottom first). `output` (the file writers) sits beside the physics layers on top of
# `io`: only sim, models and the programs see it.
set(FDYN_LAYERS math io env body aero rotor vehicle control analysis output sim models)
set(FDYN_LAYER_DEPS_math "")
set(FDYN_LAYER_DEPS_io math)
set(FDYN_LAYER_DEPS_env io)
set(FDYN_LAYER_DEPS_body io)
set(FDYN_LAYER_DEPS_aero io)
set(FDYN_LAYER_DEPS_rotor aero)
set(FDYN_LAYER_DEPS_vehicle env)
set(FDYN_LAYER_DEPS_control vehicle)
set(FDYN_LAYER_DEPS_analysis vehicle body)
set(FDYN_LAYER_DEPS_output io)
set(FDYN_LAYER_DEPS_sim control analysis output)
set(FDYN_LAYER_DEPS_models sim analysis body rotor)

set(FDYN_LAYER_ROOT ${PROJECT_BINARY_DIR}/layers)
file(REMOVE_RECURSE ${FDYN_LAYER_ROOT})

# Makes ${FDYN_LAYER_ROOT}/<root>/fdyn/<d> -> src/fdyn/<d> for each folder d of `dirs`.
function(fdyn_include_root root)
  file(MAKE_DIRECTORY ${FDYN_LAYER_ROOT}/${root}/fdyn)
  foreach(d ${ARGN})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/src/fdyn/${d} ${FDYN_LAYER_ROOT}/${root}/fdyn/${d} SYMBOLIC)
  endforeach()
endfunction()

foreach(layer ${FDYN_LAYERS})
  # The layers visible from `layer`: itself and, transitively, everything it depends on.
  set(visible ${layer})
  foreach(dep ${FDYN_LAYER_DEPS_${layer}})
    list(APPEND visible ${FDYN_LAYER_VISIBLE_${dep}})
  endforeach()
  list(REMOVE_DUPLICATES visible)
  set(FDYN_LAYER_VISIBLE_${layer} ${visible})
  fdyn_include_root(${layer} ${visible})

  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/fdyn/${layer}/*.cpp)
  add_library(fdyn_${layer} STATIC ${sources})
  target_include_directories(fdyn_${layer} PRIVATE ${FDYN_LAYER_ROOT}/${layer} ${PROJECT_BINARY_DIR}/generated)
  foreach(dep ${FDYN_LAYER_DEPS_${layer}})
    target_link_libraries(fdyn_${layer} PUBLIC fdyn_${dep})
  endforeach()
  target_link_libraries(fdyn_${layer} PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json Threads::Threads)
  target_compile_definitions(fdyn_${layer} PUBLIC FDYN_VERSION="${PROJECT_VERSION}")
endforeach()
# Kernels built a second time for AVX2 (files *_avx2.cpp; chosen at run time by a CPU check, see
# rotor/blade_kernel.hpp). No -mfma: no fused multiply-add, so their results are bit-identical.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  file(GLOB FDYN_AVX2_SOURCES ${PROJECT_SOURCE_DIR}/src/fdyn/*/*_avx2.cpp)
  set_source_files_properties(${FDYN_AVX2_SOURCES} PROPERTIES COMPILE_OPTIONS "-mavx2;-mno-fma;-ffp-contract=off")
  # The blade pass also for AVX-512 (files *_avx512.cpp), without fused multiply-add
  # (-ffp-contract=off; the kernels call no fused intrinsic), so bit-identical as well. GCC 12's
  # AVX-512 intrinsic headers trip -Wmaybe-uninitialized on their own placeholder operands.
  file(GLOB FDYN_AVX512_SOURCES ${PROJECT_SOURCE_DIR}/src/fdyn/*/*_avx512.cpp)
  set_source_files_properties(${FDYN_AVX512_SOURCES} PROPERTIES COMPILE_OPTIONS
                              "-mavx512f;-ffp-contract=off;$<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>")
  foreach(layer ${FDYN_LAYERS})
    target_compile_definitions(fdyn_${layer} PRIVATE FDYN_HAVE_AVX2_KERNELS FDYN_HAVE_AVX512_KERNELS)
  endforeach()
endif()
# The models' extra sub-commands register themselves with the command-line parser.
target_link_libraries(fdyn_models PUBLIC CLI11::CLI11)
# The DAVE-ML (AIAA S-119) reader (io/daveml.*) parses XML with pugixml.
target_link_libraries(fdyn_io PUBLIC pugixml::pugixml)

# The programs (apps/) see every layer but of the models only their registry
# (models/registry.hpp); FDYN_APPS_MODEL_EXCEPTIONS would list model folders apps may see (none).
set(FDYN_APPS_MODEL_EXCEPTIONS)
set(FDYN_APPS_VISIBLE ${FDYN_LAYER_VISIBLE_models})
list(REMOVE_ITEM FDYN_APPS_VISIBLE models)
fdyn_include_root(apps ${FDYN_APPS_VISIBLE})
file(MAKE_DIRECTORY ${FDYN_LAYER_ROOT}/apps/fdyn/models)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/src/fdyn/models/registry.hpp ${FDYN_LAYER_ROOT}/apps/fdyn/models/registry.hpp SYMBOLIC)
foreach(d ${FDYN_APPS_MODEL_EXCEPTIONS})
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/src/fdyn/${d} ${FDYN_LAYER_ROOT}/apps/fdyn/${d} SYMBOLIC)
endforeach()
add_library(fdyn_apps_includes INTERFACE)
target_include_directories(fdyn_apps_includes INTERFACE ${FDYN_LAYER_ROOT}/apps ${PROJECT_BINARY_DIR}/generated)

# Tests, benchmarks and fuzz targets link the whole library and see every header.
add_library(fdyn_core INTERFACE)
target_link_libraries(fdyn_core INTERFACE fdyn_models)
target_include_directories(fdyn_core INTERFACE ${PROJECT_SOURCE_DIR}/src ${PROJECT_BINARY_DIR}/generated)
