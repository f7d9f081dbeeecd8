# Until tests/CMakeLists.txt lists `pil`, a build can pull tests/pil in with
#   cmake -S . -B build/pil -DCMAKE_PROJECT_INCLUDE=$PWD/tests/pil/deferred_add.cmake
# (included at the end of the root directory, when every target and GoogleTest are defined; the
# sources there are named by CMAKE_CURRENT_LIST_DIR so that works as well as add_subdirectory).
function(afo_pil_deferred_add)
  if(AFO_HOST_TOOLS AND NOT TARGET test_pil)
    include(${CMAKE_SOURCE_DIR}/tests/pil/CMakeLists.txt)
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${CMAKE_SOURCE_DIR} CALL afo_pil_deferred_add)
