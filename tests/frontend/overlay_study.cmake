# The core-budget study through the m44 binary: `m44 study overlays --no-film` runs the main job
# at every overlay area of the default range, and its table, its Markdown and its SVG say exactly
# what the structure and the job's phases make them; one row is checked against `m44 run` at the
# same area, so that the study's runs are the main job's.
# -DM44=path of m44, -DWORK=a scratch directory, -DXMLLINT=xmllint or empty.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")

function(m44_run out_var)
  execute_process(COMMAND "${M44}" ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "m44 ${ARGN} exited ${rc}:\n${out}\n${err}")
  endif()
  set(${out_var} "${out}" PARENT_SCOPE)
endfunction()

function(expect what got want)
  if(NOT "${got}" STREQUAL "${want}")
    message(FATAL_ERROR "${what}: got '${got}', expected '${want}'")
  endif()
endfunction()

m44_run(out study overlays --no-film --out "${WORK}")

# The table's rows: the lines that open with an overlay area in bytes (a message's semicolons
# made commas first, so that a line stays one element of a CMake list).
string(REPLACE ";" "," safe "${out}")
string(REPLACE "\n" ";" lines "${safe}")
set(rows "")
foreach(line IN LISTS lines)
  if(line MATCHES "^ +[0-9]+  ")
    list(APPEND rows "${line}")
  endif()
endforeach()
# The structure (animsys/core/routines.cpp, 12 bytes a FORTRAN line and 160 a routine, rounded
# to 8): LOAD 13912 (with its 232 bytes of data), MAP 4240, SEQ 16080, PLAY 6960, FILM 5040,
# MEASURE 4480, REPORT 2600 (with 160 of data), SCENE 6696. The longest path SEQ > PLAY is 23040
# bytes, the smallest area (SEQ > SCENE is 22776); every segment apart needs 60008, first
# reached at 23040 + 19 * 2048 = 61952; one step more is 64000. So 21 areas that run, and the
# refused one below them: 22 rows.
list(LENGTH rows row_count)
expect("rows" "${row_count}" 22)
# The first row, whole, from the output as printed: the size below the smallest, refused.
string(CONCAT want_refused "REPORT SCENE  LOADS    LOAD MS      JOB MS  ARRAY AREA  ARRAYS AT MOST\n"
       "   23032  refused: overlay structure ANIM: the path SEQ > PLAY needs 23040 bytes; "
       "the overlay area has 23032\n   23040 ")
string(FIND "${out}" "${want_refused}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "the first row is not 23032, refused with the installation's message:\n${out}")
endif()

# A row that ran: the area, the loads of ANIMROOT LOAD MAP SEQ PLAY FILM MEASURE REPORT SCENE,
# their total, the load time, the job's time, the core for arrays and the most of it used.
function(row_fields row out_var)
  string(REGEX MATCHALL "[^ ]+" fields "${row}")
  list(LENGTH fields n)
  if(NOT n EQUAL 15)
    message(FATAL_ERROR "a row of the study without 15 figures: '${row}'")
  endif()
  set(${out_var} "${fields}" PARENT_SCOPE)
endfunction()

# The loads, at the smallest area and at the largest, and why they are the same five.
# The root ANIMROOT is read (from the 2540) when the libraries are formatted, before the job,
# and stays in the resident region: no load during the job. The job's phases then run in
# order, each entering its segments once and never coming back: LOAD reads LOAD; MAP reads MAP;
# PLAY reads SEQ and then PLAY (SEQ's son); FILM is left out by --no-film, so FILM is never
# read; REPORT reads REPORT; MEASURE and SCENE are never entered. At 23040 the linkage editor's placement
# puts LOAD at the area's origin, MAP after it, SEQ at the origin again (over LOAD and MAP),
# PLAY after SEQ, REPORT at the origin (over SEQ): each segment is overlaid only after its
# phase is over, so nothing is read twice. At 64000 every segment has its own place. Either
# way 0 1 1 1 1 0 0 1 0: five loads, with the same emulated time, since the job's timeline, and
# with it where the 2314 is in its turn at each read, does not depend on the area.
list(GET rows 1 smallest)
row_fields("${smallest}" first)
list(GET rows -1 largest)
row_fields("${largest}" last)
list(SUBLIST first 0 11 first_loads)
list(SUBLIST last 0 11 last_loads)
expect("the first working size and its loads" "${first_loads}" "23040;0;1;1;1;1;0;0;1;0;5")
expect("the largest size and its loads" "${last_loads}" "64000;0;1;1;1;1;0;0;1;0;5")

# Core for arrays is the rest of the 262144 bytes after the 40960-byte resident region and the
# overlay area, at every area; the job never has more than the same 44664 bytes of arrays (at the
# FMT12 grid of the PLAY pass, ANIM.BUFLOADS's directory buffer *BLDIR, 24 + 3520, among them).
set(expected_area 23040)
foreach(i RANGE 1 21)
  list(GET rows ${i} row)
  row_fields("${row}" fields)
  list(GET fields 0 area)
  list(GET fields 13 arrays)
  list(GET fields 14 high_water)
  math(EXPR want_arrays "262144 - 40960 - ${area}")
  expect("row ${i}'s area" "${area}" "${expected_area}")
  expect("core for arrays at ${area}" "${arrays}" "${want_arrays}")
  expect("arrays at most at ${area}" "${high_water}" 44664)
  math(EXPR expected_area "${expected_area} + 2048")
endforeach()

# The smallest area's row is what `m44 run --overlay 23040 --no-film` reports.
m44_run(run_out run --overlay 23040 --no-film --out "${WORK}/run")
list(GET first 11 load_ms)
list(GET first 12 job_ms)
string(FIND "${run_out}" "SEGMENT LOADS ${load_ms} MS:" at)
if(at EQUAL -1)
  message(FATAL_ERROR "m44 run --overlay 23040 does not report SEGMENT LOADS ${load_ms} MS")
endif()
string(FIND "${run_out}" "WHOLE JOB ${job_ms} MS" at)
if(at EQUAL -1)
  message(FATAL_ERROR "m44 run --overlay 23040 does not report WHOLE JOB ${job_ms} MS")
endif()

# The Markdown: the same 22 rows, the refused one first.
if(NOT EXISTS "${WORK}/overlay_study.md" OR NOT EXISTS "${WORK}/overlay_study.svg")
  message(FATAL_ERROR "the study wrote no overlay_study.md or overlay_study.svg in ${WORK}")
endif()
file(STRINGS "${WORK}/overlay_study.md" md_rows REGEX "^\\| [0-9]+ \\|")
list(LENGTH md_rows md_count)
expect("Markdown rows" "${md_count}" 22)
list(GET md_rows 0 md_first)
string(FIND "${md_first}" "| 23032 | refused: overlay structure ANIM: the path SEQ > PLAY" at)
expect("the Markdown's first row starts with the refusal" "${at}" 0)

# The SVG: one svg element, well-formed XML.
file(READ "${WORK}/overlay_study.svg" svg)
string(FIND "${svg}" "<svg xmlns=\"http://www.w3.org/2000/svg\"" at)
expect("the SVG opens with its svg element" "${at}" 0)
string(LENGTH "${svg}" n)
math(EXPR tail_at "${n} - 7")
string(SUBSTRING "${svg}" ${tail_at} -1 tail)
expect("the SVG ends with" "${tail}" "</svg>\n")
if(XMLLINT)
  execute_process(COMMAND "${XMLLINT}" --noout "${WORK}/overlay_study.svg" RESULT_VARIABLE rc
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "xmllint refuses the SVG:\n${err}")
  endif()
endif()
message(STATUS "m44 study overlays: 22 rows, 5 loads at 23040 and at 64000, files good")
