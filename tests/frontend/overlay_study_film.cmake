# The core-budget study with the FILM pass, in 8192-byte steps: the main job runs at 23040 to
# 47616 bytes of overlay area and fails at 55808 and 64000, where the resident region has no
# room left for the CalComp package's 1024-byte PLOTS BUFFER. The card segment loader keeps
# 8 bytes of CCWs in the resident region for every 80-byte card of the overlay area
# (emulator/machine/card_segment_library.cpp), so each 8192 bytes more of overlay area take
# about 820 bytes more of the resident region. The study writes its table and chart all the same,
# says on stderr where the job did not run, and exits 1.
# -DM44=path of m44, -DWORK=a scratch directory.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
execute_process(COMMAND "${M44}" study overlays --step 8192 --out "${WORK}" RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 1)
  message(FATAL_ERROR "m44 study overlays --step 8192 exited ${rc}, not 1:\n${out}\n${err}")
endif()
string(CONCAT want_err "m44 study overlays: the main job did not run at 2 of 6 overlay areas "
       "(55808, 64000); the table says why\n")
if(NOT err STREQUAL want_err)
  message(FATAL_ERROR "stderr:\n${err}\nexpected:\n${want_err}")
endif()
string(REPLACE ";" "," safe "${out}") # a message's semicolons would split a line in a list
string(REPLACE "\n" ";" lines "${safe}")
set(rows "")
foreach(line IN LISTS lines)
  if(line MATCHES "^ +[0-9]+  ")
    list(APPEND rows "${line}")
  endif()
endforeach()
list(LENGTH rows n)
if(NOT n EQUAL 7)
  message(FATAL_ERROR "${n} rows, not 7:\n${out}")
endif()
# The film adds one load, FILM's (over PLAY, at the small areas): six loads where the job runs.
list(GET rows 4 last_run)
string(REGEX MATCHALL "[^ ]+" fields "${last_run}")
list(SUBLIST fields 0 10 loads)
if(NOT loads STREQUAL "47616;0;1;1;1;1;1;0;1;6")
  message(FATAL_ERROR "the row at 47616: '${last_run}'")
endif()
list(GET rows 5 fails)
list(GET rows 6 fails_too)
string(CONCAT want_fails
       "   55808  failed: resident control program: no room for PLOTS BUFFER (1024 bytes, 528 bytes left)"
       ";   64000  failed: resident control program: no room for ANIM index buffer (3520 bytes, 3264 bytes left)")
if(NOT "${fails};${fails_too}" STREQUAL "${want_fails}")
  message(FATAL_ERROR "the rows that fail:\n${fails}\n${fails_too}\nexpected:\n${want_fails}")
endif()
foreach(file overlay_study.md overlay_study.svg)
  if(NOT EXISTS "${WORK}/${file}")
    message(FATAL_ERROR "the study did not write ${file} although the job failed at some areas")
  endif()
endforeach()
message(STATUS "m44 study overlays --step 8192: the film's limit at 55808 bytes, exit 1")
