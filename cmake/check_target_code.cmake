# Rejects, in the target-side code (numeric/, estimator/include, control/, firmware/, hal/include),
# what the C28x build cannot have: double (32-bit under COFF, so a silent precision change), 8-bit
# integer types (char is 16 bits on C28x and uint8_t does not exist), heap, exceptions, iostreams
# and standard containers. Comment lines are skipped.
#   cmake -DROOTS="dir1;dir2" -P check_target_code.cmake
set(patterns
  "(^|[^A-Za-z0-9_])double([^A-Za-z0-9_]|$)" "double"
  "(^|[^A-Za-z0-9_])u?int8_t([^A-Za-z0-9_]|$)" "8-bit integer type"
  "(signed|unsigned)[ \t]+char" "8-bit integer type"
  "(^|[^A-Za-z0-9_])(malloc|calloc|realloc|free)[ \t]*\\(" "heap allocation"
  "(^|[^A-Za-z0-9_])new[ \t]+[A-Za-z_]" "heap allocation"
  "(^|[^A-Za-z0-9_])(throw|try|catch)([^A-Za-z0-9_]|$)" "exceptions"
  "<iostream>|std::(vector|string|map|cout)" "iostreams or standard containers"
  "dynamic_cast|typeid" "RTTI")
set(violations 0)
foreach(root IN LISTS ROOTS)
  file(GLOB_RECURSE files "${root}/*.h" "${root}/*.hpp" "${root}/*.cpp" "${root}/*.c")
  foreach(f IN LISTS files)
    if(f MATCHES "/design/")
      continue()  # host-only design tools
    endif()
    file(STRINGS "${f}" lines)
    set(n 0)
    foreach(line IN LISTS lines)
      math(EXPR n "${n} + 1")
      string(STRIP "${line}" s)
      if(s MATCHES "^(//|\\*|/\\*)")
        continue()
      endif()
      string(REGEX REPLACE "//.*$" "" code "${line}")
      list(LENGTH patterns np)
      math(EXPR last "${np} - 1")
      foreach(i RANGE 0 ${last} 2)
        math(EXPR j "${i} + 1")
        list(GET patterns ${i} re)
        list(GET patterns ${j} what)
        if(code MATCHES "${re}")
          message("${f}:${n}: ${what}: ${s}")
          math(EXPR violations "${violations} + 1")
        endif()
      endforeach()
    endforeach()
  endforeach()
endforeach()
if(violations GREATER 0)
  message(FATAL_ERROR "${violations} firmware-rule violation(s)")
endif()
message("target code clean")
