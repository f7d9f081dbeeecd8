# The Cortex-M4F image contains the product's estimator only: its ISR is instantiated with
# est::ProductLaws, and no symbol of the host tools' research options (estimator/research/:
# SelectableLaws, the alternative gain designs, the eq. (35) Rs law) is linked in, so none of them
# can be a run-time branch on target.
#   cmake -DNM=arm-none-eabi-nm -DELF=afo_pil_m4.elf -P check_product_image.cmake
execute_process(COMMAND ${NM} -C ${ELF} OUTPUT_VARIABLE symbols RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${NM} failed on ${ELF}")
endif()
if(NOT symbols MATCHES "ProductLaws<")
  message(FATAL_ERROR "${ELF}: no symbol of est::ProductLaws (the ISR must be built with the product laws)")
endif()
string(REGEX MATCHALL "[^\n]*(research|SelectableLaws|popov|plan_gain)[^\n]*" found "${symbols}")
if(found)
  message(FATAL_ERROR "${ELF}: research symbols in the target image:\n${found}")
endif()
message("product laws only")
