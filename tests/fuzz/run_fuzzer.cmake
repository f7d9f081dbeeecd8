# Runs one libFuzzer target for SECONDS and/or RUNS executions (make fuzz), whichever ends first, on a
# fresh copy of its seed corpus (libFuzzer adds the inputs it finds to the first corpus folder; the
# committed seeds stay untouched). Prints the executions and the coverage libFuzzer reports.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/corpus ${WORK}/artifacts)
# Seeds may name files of the source tree as @AFO_ROOT@/... (scenario seeds name a motor file).
file(GLOB seeds ${SEEDS}/*)
foreach(seed IN LISTS seeds)
  get_filename_component(name ${seed} NAME)
  file(READ ${seed} text)
  string(REPLACE "@AFO_ROOT@" "${ROOT}" text "${text}")
  file(WRITE ${WORK}/corpus/${name} "${text}")
endforeach()
set(limit "")
if(RUNS)
  list(APPEND limit -runs=${RUNS})
endif()
if(SECONDS)
  list(APPEND limit -max_total_time=${SECONDS})  # with RUNS: whichever comes first
endif()
execute_process(COMMAND ${FUZZER} ${limit} -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
                        -artifact_prefix=${WORK}/artifacts/ ${WORK}/corpus
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REGEX MATCH "Done [0-9]+ runs[^\n]*" done "${err}")
# The last status line (#N DONE/pulse cov: C ft: F corp: ...) carries the coverage.
string(REGEX MATCHALL "#[0-9]+[ \t]+[A-Z]+[ \t]+cov: [0-9]+ ft: [0-9]+ corp: [^\n]*" status "${err}")
list(LENGTH status n_status)
set(coverage "")
if(n_status GREATER 0)
  list(GET status -1 coverage)
endif()
get_filename_component(target_name ${FUZZER} NAME)
message("${target_name}: ${done}; ${coverage}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "fuzzer ${FUZZER} failed (exit ${rc}); crash input in ${WORK}/artifacts\n${err}")
endif()
