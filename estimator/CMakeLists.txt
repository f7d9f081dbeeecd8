# The estimator sees the numeric core and nothing else: no hal/, firmware/ or plant_sim/ include path.
add_library(afo_estimator INTERFACE)
target_include_directories(afo_estimator INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(afo_estimator INTERFACE afo_numeric)
