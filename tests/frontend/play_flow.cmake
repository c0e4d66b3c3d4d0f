# R-V2, R-V3 through the m44 binary: the main job keeps its frames' buffer loads on the pack
# with their directory; `m44 play` on that pack plays a sequence's loads without computing a
# frame, with exact figures; a name the directory does not hold, and a pack without the
# directory, are refused (exit 1) naming the pack and the sequence.
# -DM44=path of m44, -DWORK=a scratch directory.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(pack "${WORK}/anim01.2314")

function(m44_run expect_rc out_var err_var)
  execute_process(COMMAND "${M44}" ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL ${expect_rc})
    message(FATAL_ERROR "m44 ${ARGN} exited ${rc}, not ${expect_rc}:\n${out}\n${err}")
  endif()
  set(${out_var} "${out}" PARENT_SCOPE)
  set(${err_var} "${err}" PARENT_SCOPE)
endfunction()

function(expect_text what text expected)
  if(NOT "${text}" STREQUAL "${expected}")
    message(FATAL_ERROR "${what}:\n--- got\n${text}\n--- expected\n${expected}")
  endif()
endfunction()

m44_run(0 out err run --out "${WORK}" --no-film)
m44_run(0 out err play "${pack}" RUN)
string(REGEX MATCH "^[^\n]*\n[^\n]*\n[^\n]*\n[^\n]*\n" head "${out}")
# RUN's 21 frames of 350 bytes, each read by channel program and loaded into the 2250, all on
# time: the blocks lie six to a rotation's worth of reads, so frames 1, 7, 13 and 19 wait longest.
# (The display buffer's allocation walks past the directory buffer *BLDIR, 20,750 ns of name
# search and first fit, so the first read starts later and the disk has less far to turn.)
string(CONCAT want_run "${pack}: RUN, 21 stored buffer loads, none computed\n"
  "PLAYED FROM THE PACK (ANIM.BUFLOADS) AT 24 A SECOND:\n"
  "  21 BUFFER LOADS, 21 ON TIME; SLOWEST READ AND LOAD 36.269 MS (A FRAME HAS 41.667); "
  "24.000 FRAMES A SECOND ACHIEVED\n"
  "  RUN FRAME 1        350 BYTES  READ   35.855 MS  LOAD   0.414 MS  ON TIME\n")
expect_text("m44 play RUN" "${head}" "${want_run}")
string(FIND "${out}" "  RUN FRAME 7        350 BYTES  READ   35.855 MS  LOAD   0.414 MS  ON TIME\n" seventh)
if(seventh EQUAL -1)
  message(FATAL_ERROR "m44 play RUN: frame 7 does not wait as frame 1 does:\n${out}")
endif()
m44_run(1 out err play "${pack}" JUMP)
expect_text("m44 play JUMP" "${err}"
  "m44 play: ${pack}: sequence JUMP: ANIM.BUFLOADS holds no buffer loads of it\n")
m44_run(0 out err pack init "${WORK}/empty.2314" ANIM02)
m44_run(1 out err play "${WORK}/empty.2314" RUN)
expect_text("m44 play on a pack without the directory" "${err}"
  "m44 play: ${WORK}/empty.2314: sequence RUN: the pack holds no ANIM.BUFLOADS: no buffer loads were stored on it\n")
message(STATUS "m44 play: ok")
