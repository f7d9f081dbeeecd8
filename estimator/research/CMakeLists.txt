# Research options of the observer (other gain designs, the paper's eq. (35) Rs law, other series
# orders), for the host tools' studies. Written to the target rules, but linked only by host code:
# the firmware (afo_firmware) never sees this include path.
add_library(afo_estimator_research INTERFACE)
target_include_directories(afo_estimator_research INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(afo_estimator_research INTERFACE afo_estimator)
