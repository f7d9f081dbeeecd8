# Runs one libFuzzer target for SECONDS on a fresh copy of its seed corpus (libFuzzer adds the
# inputs it finds to the first corpus folder; the committed seeds stay untouched).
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
execute_process(COMMAND ${FUZZER} -max_total_time=${SECONDS} -timeout=10 -rss_limit_mb=2048
                        -artifact_prefix=${WORK}/artifacts/ ${WORK}/corpus
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REGEX MATCH "Done [0-9]+ runs[^\n]*" done "${err}")
message("${done}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "fuzzer ${FUZZER} failed (exit ${rc}); crash input in ${WORK}/artifacts\n${err}")
endif()
