cmake_policy(SET CMP0053 NEW)  # so "@CASE@" below is text, not a variable reference
# Runs one golden case: ILP, CASE (path to case.pl). The command line is
# `ilp run CASE -g main` unless CASE's folder has <name>.args (one argument per line,
# @CASE@ replaced by the case path). Expected stdout+stderr and exit code: <name>.expected,
# whose first line may be "# exit N" (default 0).
get_filename_component(dir ${CASE} DIRECTORY)
get_filename_component(name ${CASE} NAME_WE)
set(args run ${CASE} -g main)
if(EXISTS ${dir}/${name}.args)
  file(STRINGS ${dir}/${name}.args lines)
  set(args "")
  foreach(l ${lines})
    string(REPLACE "@CASE@" "${CASE}" l "${l}")
    string(REPLACE "@DIR@" "${dir}" l "${l}")
    list(APPEND args "${l}")
  endforeach()
endif()
execute_process(COMMAND ${ILP} ${args} WORKING_DIRECTORY ${dir}
                OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
file(READ ${dir}/${name}.expected expected)
set(want_rc 0)
if(expected MATCHES "^# exit ([0-9]+)\n")
  set(want_rc ${CMAKE_MATCH_1})
  string(REGEX REPLACE "^# exit [0-9]+\n" "" expected "${expected}")
endif()
set(actual "${out}${err}")
# Paths differ between machines: show the case folder as @DIR@.
string(REPLACE "${dir}/" "@DIR@/" actual "${actual}")
if(NOT rc MATCHES "^[0-9]+$")
  message(FATAL_ERROR "${name}: crashed (${rc})\n${actual}")
endif()
if(NOT rc EQUAL want_rc)
  message(FATAL_ERROR "${name}: exit code ${rc}, expected ${want_rc}\n${actual}")
endif()
if(NOT actual STREQUAL expected)
  file(WRITE ${dir}/${name}.actual "${actual}")
  message(FATAL_ERROR "${name}: output differs from ${name}.expected (see ${name}.actual)\n--- got:\n${actual}\n--- expected:\n${expected}")
endif()
