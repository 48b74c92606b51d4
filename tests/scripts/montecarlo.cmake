# Monte Carlo studies: the same files whatever the split of runs over threads and MPI ranks, and
# the study's report page (pass rates and histograms first) rendered in headless Chromium.
set(_mc_study ${PROJECT_SOURCE_DIR}/tests/fixtures/montecarlo/drop.yaml)
set(_mc_work ${PROJECT_BINARY_DIR}/test_montecarlo)
find_program(FDYN_MPIRUN NAMES mpirun)
find_program(FDYN_CHROMIUM NAMES chromium chromium-browser)
set(_mc_args $<TARGET_FILE:fdyn> ${_mc_study} ${_mc_work}/split)
if(MPI_C_FOUND AND FDYN_MPIRUN)
  list(APPEND _mc_args --mpirun ${FDYN_MPIRUN})
elseif(FDYN_BUILD_TESTS)
  message(WARNING "montecarlo: MPI comparison skipped (needs openmpi-bin, libopenmpi-dev: scripts/deps.sh)")
endif()
if(EXISTS /usr/bin/python3)
  add_test(NAME montecarlo.split_identical COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/scripts/check_montecarlo.py ${_mc_args})
  set_tests_properties(montecarlo.split_identical PROPERTIES TIMEOUT 300 FIXTURES_SETUP montecarlo_out)
  if(FDYN_VIEWER_AVAILABLE AND FDYN_CHROMIUM)
    add_test(NAME report.render_montecarlo_study
      COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/scripts/check_report.py
              $<TARGET_FILE:fdyn> ${FDYN_CHROMIUM} ${_mc_work}/split/j1 ${_mc_work}/report
              --min-plots 2 --runs 0 --webgl 0 --first montecarlo --collapsed all-values
              --sections montecarlo,mc-histograms,mc-dispersions,all-values)
    set_tests_properties(report.render_montecarlo_study PROPERTIES TIMEOUT 120 FIXTURES_REQUIRED montecarlo_out)
  endif()
endif()
