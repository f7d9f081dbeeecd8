# The paper's Fig. 7 in the closed loop (tools/sensitivity/paper_sensitivity_rs.py): with Rs
# adaptation the steady speed error stays below 2 % of rated speed wherever the estimator is stable.
find_program(AFO_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(AFO_SYSTEM_PYTHON)
  add_test(NAME paper_sensitivity_rs
    COMMAND ${AFO_SYSTEM_PYTHON} ${CMAKE_SOURCE_DIR}/tools/sensitivity/paper_sensitivity_rs.py
            ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/out --jobs 2)
  # COST: one of the longest tests (two processes), started first by `ctest -j`.
  set_tests_properties(paper_sensitivity_rs PROPERTIES TIMEOUT 900 LABELS "scenario" COST 30 PROCESSORS 2)
endif()
