# Runs the compiler on SRC (include path INC) and prints its diagnostics, so that the test's
# PASS_REGULAR_EXPRESSION can check what the error names. Fails if the file compiles.
execute_process(COMMAND ${CXX} -std=c++03 -fsyntax-only -I${INC} ${SRC} RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_VARIABLE out)
message("${err}${out}")
if(rc EQUAL 0)
  message(FATAL_ERROR "${SRC} compiled, but must not")
endif()
