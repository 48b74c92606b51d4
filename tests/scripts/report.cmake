# Script tests of the results tools: the HTML report rendered in headless Chromium,
# `fdyn plot` (matplotlib figures) and `fdyn index`. Included by the top CMakeLists.txt.
set(_fx ${PROJECT_SOURCE_DIR}/tests/fixtures/report)
set(_work ${PROJECT_BINARY_DIR}/test_report)
find_program(FDYN_CHROMIUM NAMES chromium chromium-browser)
set(FDYN_SYSTEM_PYTHON /usr/bin/python3)

if(FDYN_VIEWER_AVAILABLE AND FDYN_CHROMIUM AND EXISTS ${FDYN_SYSTEM_PYTHON})
  add_test(NAME report.render_tiltrotor_run
    COMMAND ${FDYN_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/tests/scripts/check_report.py
            $<TARGET_FILE:fdyn> ${FDYN_CHROMIUM} ${_fx}/tiltrotor ${_work}/tiltrotor
            --min-plots 20 --runs 1 --sections summary,view3d,group-paper000,group-controls,group-rotor,analyses,all-values
            --first summary --collapsed all-values)
  add_test(NAME report.render_high_alpha_study
    COMMAND ${FDYN_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/tests/scripts/check_report.py
            $<TARGET_FILE:fdyn> ${FDYN_CHROMIUM} ${_fx}/high_alpha ${_work}/high_alpha
            --min-plots 10 --runs 2 --sections summary,view3d,group-paper001,analyses,all-values --first summary)
  set_tests_properties(report.render_tiltrotor_run report.render_high_alpha_study PROPERTIES TIMEOUT 120)
elseif(FDYN_BUILD_TESTS)
  message(WARNING "report rendering tests skipped: need node/npm (viewer) and chromium (scripts/deps.sh)")
endif()

if(EXISTS ${FDYN_SYSTEM_PYTHON})
  add_test(NAME report.index
    COMMAND ${FDYN_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/tests/scripts/check_index.py
            $<TARGET_FILE:fdyn> ${_fx} ${_work}/index)
  add_test(NAME report.plot_figures
    COMMAND ${FDYN_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/tests/scripts/check_plot.py
            $<TARGET_FILE:fdyn> ${_fx} ${_work}/plot)
  set_tests_properties(report.plot_figures report.index PROPERTIES TIMEOUT 120)
endif()
