# docs/nesc_results.md is current: tools/nesc/make_nesc_docs.py --check flies every NESC check
# case, compares it with its references and with the committed tables (wall times aside,
# figures to 1 % or round-off), and fails when the page is stale or a case is outside its
# tolerance (data/nesc/tolerances.csv). Included by the top CMakeLists.txt.
if(EXISTS /usr/bin/python3)
  add_test(NAME docs.nesc_results_current
    COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/nesc/make_nesc_docs.py --check
            --fdyn $<TARGET_FILE:fdyn> --out ${PROJECT_BINARY_DIR}/test_nesc_docs)
  set_tests_properties(docs.nesc_results_current PROPERTIES TIMEOUT 120)
endif()
