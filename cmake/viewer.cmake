# The HTML report's viewer: viewer/ is an npm project (uPlot, three.js, esbuild; versions pinned
# by viewer/package-lock.json). At build time `npm ci` installs it (again only when the lock file
# changes) and `node build.mjs` bundles it into ONE template file,
#   ${PROJECT_BINARY_DIR}/viewer/report_template.html,
# rebuilt whenever a viewer source changes. The report writer (src/fdyn/output/report.cpp) has that
# path compiled in and also looks for viewer/report_template.html next to the program.
# Include this file after the layer targets are defined (cmake/layers.cmake).
option(FDYN_BUILD_VIEWER "Build the HTML report template (needs node and npm)" ON)

set(FDYN_VIEWER_SOURCE_DIR ${PROJECT_SOURCE_DIR}/viewer)
set(FDYN_VIEWER_TEMPLATE ${PROJECT_BINARY_DIR}/viewer/report_template.html)
set(FDYN_VIEWER_AVAILABLE OFF)

if(FDYN_BUILD_VIEWER)
  find_program(FDYN_NODE node)
  find_program(FDYN_NPM npm)
  if(NOT FDYN_NODE OR NOT FDYN_NPM)
    message(WARNING "node/npm not found: the HTML report template is not built (scripts/deps.sh installs them)")
  else()
    set(FDYN_VIEWER_AVAILABLE ON)
    set(_stamp ${PROJECT_BINARY_DIR}/viewer/npm-ci.stamp)
    add_custom_command(
      OUTPUT ${_stamp}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/viewer
      COMMAND ${FDYN_NPM} ci --no-audit --no-fund --loglevel=error
      COMMAND ${CMAKE_COMMAND} -E touch ${_stamp}
      DEPENDS ${FDYN_VIEWER_SOURCE_DIR}/package.json ${FDYN_VIEWER_SOURCE_DIR}/package-lock.json
      WORKING_DIRECTORY ${FDYN_VIEWER_SOURCE_DIR}
      COMMENT "viewer: npm ci (uPlot, three.js, esbuild from viewer/package-lock.json)"
      VERBATIM)
    file(GLOB _viewer_sources CONFIGURE_DEPENDS ${FDYN_VIEWER_SOURCE_DIR}/src/*)
    add_custom_command(
      OUTPUT ${FDYN_VIEWER_TEMPLATE}
      COMMAND ${FDYN_NODE} ${FDYN_VIEWER_SOURCE_DIR}/build.mjs --out ${FDYN_VIEWER_TEMPLATE}
      DEPENDS ${_stamp} ${FDYN_VIEWER_SOURCE_DIR}/build.mjs ${_viewer_sources}
      WORKING_DIRECTORY ${FDYN_VIEWER_SOURCE_DIR}
      COMMENT "viewer: bundling the report template"
      VERBATIM)
    add_custom_target(fdyn_viewer ALL DEPENDS ${FDYN_VIEWER_TEMPLATE})
    if(TARGET fdyn_output)
      set_property(SOURCE ${PROJECT_SOURCE_DIR}/src/fdyn/output/report.cpp APPEND PROPERTY
        COMPILE_DEFINITIONS FDYN_REPORT_TEMPLATE_FILE="${FDYN_VIEWER_TEMPLATE}")
      add_dependencies(fdyn_output fdyn_viewer)
    endif()
  endif()
endif()
