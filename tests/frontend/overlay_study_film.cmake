# The core-budget study with the FILM pass, in 8192-byte steps: the main job runs at every area
# from 23040 to 72192 bytes with the same six loads (FILM's over PLAY added to the five of the
# job without film) and the same times; only the core left for arrays falls, by 8192 a row.
# (The binary-deck loader's CCWs are sized by the largest segment, the root, not by the area, so
# a larger area takes nothing from the resident region.) The job's 211239.927 ms: the LOAD job's
# own checks and builds charged (issue 12, 37.9 ms more CPU) move it on by one 2314 turn, 25 ms.
# Then 214590.920 ms: the busiest core map lists ANIM.BUFLOADS's directory buffer *BLDIR (in the
# array area while the PLAY pass records, 3544 bytes more at most), so the printing has one more
# line on the 1403 and takes 57.285 ms longer; the PLAY pass's extra CPU (its chain walks step
# over *BLDIR) is absorbed by its waits for the 24-a-second clock, but FILM's segment read
# starts elsewhere in the pack's turn: 4.995 ms sooner (389.866 to 384.871 ms of loads).
# Then 214490.920 ms: the SCENE segment (which the job never enters) makes ANIM.OVERLAYS one
# track longer (28 blocks, 14 tracks), so ANIM.BUFLOADS, allocated after it by the PLAY pass,
# starts a track further on, and the playback's reads of WOMRUN frames 11-14 meet the pack at
# other points of its turn: the PLAY pass is 100.000 ms shorter. Every segment's place, entries,
# loads and load times are as they were.
# Then 215190.920 ms: the 2250 and CalComp packages compute on the emulated unit (616 ms more
# CPU in the PLAY and FILM passes): the FILM pass ends 28 turns of the pack later, and FILM's read
# starts 1.419 ms later in its turn (386.290 ms of loads).
# -DM44=path of m44, -DWORK=a scratch directory.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
execute_process(COMMAND "${M44}" study overlays --step 8192 --out "${WORK}" RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "m44 study overlays --step 8192 exited ${rc}:\n${out}\n${err}")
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
if(NOT n EQUAL 8)
  message(FATAL_ERROR "${n} rows, not 8:\n${out}")
endif()
set(area 23040)
set(arrays 198144)
foreach(i RANGE 1 7)
  list(GET rows ${i} row)
  string(REGEX MATCHALL "[^ ]+" fields "${row}")
  string(JOIN " " got ${fields})
  if(NOT got STREQUAL "${area} 0 1 1 1 1 1 0 1 0 6 386.290 215190.920 ${arrays} 44664")
    message(FATAL_ERROR "the row at ${area}: '${row}'")
  endif()
  math(EXPR area "${area} + 8192")
  math(EXPR arrays "${arrays} - 8192")
endforeach()
foreach(file overlay_study.md overlay_study.svg)
  if(NOT EXISTS "${WORK}/${file}")
    message(FATAL_ERROR "the study did not write ${file}")
  endif()
endforeach()
