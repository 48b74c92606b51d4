# The layering is enforced by the build (cmake/layers.cmake): this test proves it. For every
# layer it preprocesses a file whose first line includes a header of a layer it must not use,
# against that layer's include root, and expects the preprocessor to fail. Included by the top
# CMakeLists.txt.
set(_layer_args "")
foreach(layer ${FDYN_LAYERS})
  list(JOIN FDYN_LAYER_VISIBLE_${layer} "," _vis)
  list(APPEND _layer_args "${layer}=${_vis}")
endforeach()
list(JOIN _layer_args ";" _layer_arg_string)
add_test(NAME layering.upward_includes_fail
  COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} -DROOT=${FDYN_LAYER_ROOT} -DSRC=${PROJECT_SOURCE_DIR}/src/fdyn
          "-DLAYERS=${_layer_arg_string}" -DWORK=${PROJECT_BINARY_DIR}/test_layering
          -P ${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake)
set_tests_properties(layering.upward_includes_fail PROPERTIES TIMEOUT 120)
