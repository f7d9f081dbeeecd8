# The firmware rules of docs/firmware.md, checked on the source text of the target-side code
# (numeric/, estimator/ except estimator/design, control/, firmware/, hal/include, hal/cortex_m,
# hal/c2000): what the C28x build cannot have or the ISR must not do.
#
#   cmake -DROOTS="dir_or_file;..." [-DEXCLUDE="dir;..."] -P check_target_code.cmake
#
# Prints one line per violation, `FILE:LINE: RULE: code`, and fails with the counts (violations,
# files with one, files checked); prints
# "target code clean" otherwise. Comments and string and character literals are removed first
# (block comments across lines and after code included), so a rule word in a comment is not a
# violation and one after a comment is. The rules (RULE is the name printed):
#   double                  the type (32 bits on the C28x under COFF: a silent precision change)
#   unsuffixed float literal 0.5 instead of 0.5f is a double constant
#   8-bit integer type      int8_t, uint8_t, int_least8_t, int_fast8_t (and unsigned), signed or
#                           unsigned char: the C28x's char is 16 bits and has no 8-bit type
#   heap                    new (any form: new T, new (std::nothrow) T, placement), delete,
#                           malloc, calloc, realloc, free, alloca
#   exceptions              throw, try, catch
#   RTTI                    dynamic_cast, typeid
#   standard library        std:: anything (the rules allow <stdint.h> and <math.h>-level math)
#   standard header         #include <...> other than <stdint.h> and <math.h>
#   stdio                   printf, puts, fopen and the other <stdio.h> functions
#   mutable static          a static variable that is not const: state outside the drive object
# The compiler checks the rest (firmware/CMakeLists.txt: C++03 -pedantic-errors -Werror
# -fno-exceptions -fno-rtti, for the float and the fixed-point instantiation).
cmake_minimum_required(VERSION 3.22)

set(rules
  "double" "(^|[^A-Za-z0-9_])double([^A-Za-z0-9_]|$)"
  "unsuffixed float literal" "(^|[^A-Za-z0-9_.])([0-9]+[.][0-9]*|[.][0-9]+)([eE][-+]?[0-9]+)?([^A-Za-z0-9_.]|$)"
  "unsuffixed float literal" "(^|[^A-Za-z0-9_.])[0-9]+[eE][-+]?[0-9]+([^A-Za-z0-9_.]|$)"
  "8-bit integer type" "(^|[^A-Za-z0-9_])u?int(_least|_fast)?8_t([^A-Za-z0-9_]|$)"
  "8-bit integer type" "(^|[^A-Za-z0-9_])(signed|unsigned)[ \t]+char([^A-Za-z0-9_]|$)"
  "heap" "(^|[^A-Za-z0-9_])(new|delete)([^A-Za-z0-9_]|$)"
  "heap" "(^|[^A-Za-z0-9_])(malloc|calloc|realloc|free|alloca)[ \t]*[(]"
  "exceptions" "(^|[^A-Za-z0-9_])(throw|try|catch)([^A-Za-z0-9_]|$)"
  "RTTI" "(^|[^A-Za-z0-9_])(dynamic_cast|typeid)([^A-Za-z0-9_]|$)"
  "standard library" "(^|[^A-Za-z0-9_])std[ \t]*::"
  "stdio" "(^|[^A-Za-z0-9_])(printf|fprintf|sprintf|snprintf|vprintf|vsnprintf|puts|fputs|putchar|getchar|fopen|fclose|fread|fwrite|fgets|scanf|sscanf|perror)[ \t]*[(]")
list(LENGTH rules n_rules)
math(EXPR last_rule "${n_rules} - 1")

# Placeholders for the characters CMake's list handling would misread: ';' separates list
# elements, and a '[' ... ']' pair protects the separators inside it.
string(ASCII 1 kSemicolon)
string(ASCII 2 kOpenBracket)
string(ASCII 3 kCloseBracket)
string(ASCII 4 kBackslash)  # a backslash before a separator would escape it (a macro's line continuation)

# `line` without comments and literals; `in_comment` carries a block comment across lines.
function(strip_line line in_comment out_code out_in_comment)
  set(code "")
  set(rest "${line}")
  while(NOT rest STREQUAL "")
    if(in_comment)
      string(FIND "${rest}" "*/" p)
      if(p EQUAL -1)
        set(rest "")
        break()
      endif()
      math(EXPR p "${p} + 2")
      string(SUBSTRING "${rest}" ${p} -1 rest)
      set(in_comment OFF)
      string(APPEND code " ")
      continue()
    endif()
    set(first -1)
    set(token "")
    foreach(t "//" "/*" "\"" "'")
      string(FIND "${rest}" "${t}" p)
      if(NOT p EQUAL -1 AND (first EQUAL -1 OR p LESS first))
        set(first ${p})
        set(token "${t}")
      endif()
    endforeach()
    if(first EQUAL -1)
      string(APPEND code "${rest}")
      break()
    endif()
    string(SUBSTRING "${rest}" 0 ${first} before)
    string(APPEND code "${before}")
    if(token STREQUAL "//")
      break()
    endif()
    if(token STREQUAL "/*")
      math(EXPR p "${first} + 2")
      string(SUBSTRING "${rest}" ${p} -1 rest)
      set(in_comment ON)
      string(APPEND code " ")
      continue()
    endif()
    # A string or character literal: skip to its closing quote (escapes included).
    math(EXPR p "${first} + 1")
    string(SUBSTRING "${rest}" ${p} -1 rest)
    if(token STREQUAL "\"")
      string(REGEX MATCH "^([^\"${kBackslash}]|${kBackslash}.)*\"" lit "${rest}")
    else()
      string(REGEX MATCH "^([^'${kBackslash}]|${kBackslash}.)*'" lit "${rest}")
    endif()
    string(APPEND code "${token}${token}")
    if(lit STREQUAL "")
      set(rest "")
    else()
      string(LENGTH "${lit}" n)
      string(SUBSTRING "${rest}" ${n} -1 rest)
    endif()
  endwhile()
  set(${out_code} "${code}" PARENT_SCOPE)
  set(${out_in_comment} ${in_comment} PARENT_SCOPE)
endfunction()

# True if `code` declares a static variable that is not const. `static` before a function (its
# parameter list holds declarations, or nothing) or before const/constexpr/inline is allowed.
function(is_mutable_static code out)
  set(${out} FALSE PARENT_SCOPE)
  if(NOT code MATCHES "(^|[^A-Za-z0-9_])static[ \t]+(.*)$")
    return()
  endif()
  set(after "${CMAKE_MATCH_2}")
  if(after MATCHES "^(const|constexpr|inline)([^A-Za-z0-9_]|$)")
    return()
  endif()
  # type name ( params ) { : a function definition, whatever its parameters (unnamed ones included)
  if(after MATCHES "^[A-Za-z_][A-Za-z0-9_:<>, \t*&]*[ \t*&][A-Za-z_][A-Za-z0-9_]*[ \t]*[(][^()]*[)][ \t]*(const[ \t]*)?[{]")
    return()
  endif()
  # type name ( params ) -- or the start of a parameter list continued on the next line
  if(after MATCHES "^[A-Za-z_][A-Za-z0-9_:<>, \t*&]*[ \t*&][A-Za-z_][A-Za-z0-9_]*[ \t]*[(]([^()]*)([)]|$)")
    set(params "${CMAKE_MATCH_1}")
    string(STRIP "${params}" params)
    if(params STREQUAL "" OR params STREQUAL "void")
      return()
    endif()
    string(REPLACE "," "${kSemicolon}" parts "${params}")
    string(REPLACE "${kSemicolon}" ";" parts "${parts}")
    set(all_declarations TRUE)
    foreach(part IN LISTS parts)
      string(STRIP "${part}" part)
      if(NOT part MATCHES "^(const[ \t]+)?[A-Za-z_][A-Za-z0-9_:<>]*([ \t]*[*&]+[ \t]*|[ \t]+)(const[ \t]+)?[*&]*[A-Za-z_][A-Za-z0-9_]*([ \t]*=.*)?$"
         AND NOT part STREQUAL "")
        set(all_declarations FALSE)
      endif()
    endforeach()
    if(all_declarations)
      return()
    endif()
  endif()
  set(${out} TRUE PARENT_SCOPE)
endfunction()

set(files "")
foreach(root IN LISTS ROOTS)
  if(IS_DIRECTORY "${root}")
    file(GLOB_RECURSE found "${root}/*.h" "${root}/*.hpp" "${root}/*.cpp" "${root}/*.c")
    list(APPEND files ${found})
  elseif(EXISTS "${root}")
    list(APPEND files "${root}")
  else()
    message(FATAL_ERROR "check_target_code: no such file or directory: ${root}")
  endif()
endforeach()
foreach(ex IN LISTS EXCLUDE)
  list(FILTER files EXCLUDE REGEX "^${ex}/")
endforeach()
list(REMOVE_DUPLICATES files)
list(SORT files)

set(violations 0)
set(bad_files 0)
foreach(f IN LISTS files)
  set(file_violations ${violations})
  file(READ "${f}" content)
  string(REPLACE ";" "${kSemicolon}" content "${content}")
  string(REPLACE "[" "${kOpenBracket}" content "${content}")
  string(REPLACE "]" "${kCloseBracket}" content "${content}")
  string(REPLACE "\\" "${kBackslash}" content "${content}")
  string(REPLACE "\n" ";" lines "${content}")
  set(n 0)
  set(in_comment OFF)
  foreach(line IN LISTS lines)
    math(EXPR n "${n} + 1")
    strip_line("${line}" ${in_comment} code in_comment)
    string(REPLACE "${kSemicolon}" ";" code "${code}")
    set(found "")
    foreach(i RANGE 0 ${last_rule} 2)
      math(EXPR j "${i} + 1")
      list(GET rules ${i} what)
      list(GET rules ${j} re)
      if(code MATCHES "${re}")
        list(APPEND found "${what}")
      endif()
    endforeach()
    if(code MATCHES "^[ \t]*#[ \t]*include[ \t]*<" AND NOT code MATCHES "^[ \t]*#[ \t]*include[ \t]*<(stdint|math)[.]h>")
      list(APPEND found "standard header")
    endif()
    is_mutable_static("${code}" mutable)
    if(mutable)
      list(APPEND found "mutable static")
    endif()
    list(REMOVE_DUPLICATES found)
    foreach(what IN LISTS found)
      string(REPLACE "${kSemicolon}" ";" shown "${line}")
      string(REPLACE "${kOpenBracket}" "[" shown "${shown}")
      string(REPLACE "${kCloseBracket}" "]" shown "${shown}")
      string(REPLACE "${kBackslash}" "\\" shown "${shown}")
      string(STRIP "${shown}" shown)
      message("${f}:${n}: ${what}: ${shown}")
      math(EXPR violations "${violations} + 1")
    endforeach()
  endforeach()
  if(violations GREATER file_violations)
    math(EXPR bad_files "${bad_files} + 1")
  endif()
endforeach()
list(LENGTH files n_files)
if(violations GREATER 0)
  message(FATAL_ERROR "${violations} firmware-rule violation(s) in ${bad_files} of ${n_files} file(s)")
endif()
message("target code clean (${n_files} files)")
