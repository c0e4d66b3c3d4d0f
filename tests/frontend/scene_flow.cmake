# `m44 scene` through the binary (R-K1-R-K4, R-D1-R-D3; docs/scenes.md, "The command"): a fresh
# pack, the shipped MAN and WOMAN deck, then tests/frontend/scene_street.deck: two activities on
# RUN (RUNR at cel 1 and RUNL at cel 2), a camera that pans and zooms out over frames 1-6
# (PAN), nothing for frames 7-9, and a hold over frames 10-12 (ZOOM). Frames 1, 4, 7, 10: frame 7
# is in the gap and is skipped with the warning, then filled with --fill-gaps; bad options are
# refused naming the option. -DM44=path of m44, -DDECK=the shipped deck, -DSCENE_DECK=the
# scene's deck, -DWORK=a scratch directory.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(pack "${WORK}/anim01.2314")

function(m44_step want_rc expect)
  execute_process(COMMAND "${M44}" ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL want_rc)
    message(FATAL_ERROR "m44 ${ARGN} exited ${rc}, not ${want_rc}:\n${out}\n${err}")
  endif()
  string(FIND "${out}${err}" "${expect}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "m44 ${ARGN}: no '${expect}' in:\n${out}\n${err}")
  endif()
  message(STATUS "m44 ${ARGN}: ok")
endfunction()

m44_step(0 "volume ANIM01 written" pack init "${pack}" ANIM01)
m44_step(0 "ANIM.SEQ.LIB" lib format "${pack}")
m44_step(0 "36 ITEMS STORED" lib load "${pack}" "${DECK}")
m44_step(0 "STORED" lib load "${pack}" "${SCENE_DECK}")
# The header, the gap's warning, two activities a frame, 162 points in 656 bytes of list.
m44_step(0 "FRAMES 7-9 (VACANT ROWS 2-3, BETWEEN PAN AND ZOOM)"
         scene "${pack}" STREET --by 3 --lens TV --out "${WORK}/faces")
m44_step(0 "    7           2  NO CAMERA: SCENE STREET: FRAMES 7-9 HAVE NO CAMERA INSTRUCTION"
         scene "${pack}" STREET --by 3 --lens TV)
m44_step(0 "    4           2     162         656" scene "${pack}" STREET --by 3 --lens TV)
m44_step(0 "4 frames shown" scene "${pack}" STREET --by 3 --fill-gaps)
foreach(f 1 4 10)
  if(NOT EXISTS "${WORK}/faces/frame_0000${f}.png" AND NOT EXISTS "${WORK}/faces/frame_000${f}.png")
    message(FATAL_ERROR "frame ${f}'s face was not written")
  endif()
endforeach()
if(EXISTS "${WORK}/faces/frame_00007.png")
  message(FATAL_ERROR "frame 7, in the gap, was shown")
endif()
m44_step(2 "--by 0: not a frame number" scene "${pack}" STREET --by 0)
m44_step(2 "--lens 8mm: not a lens (16mm, 35mm or TV)" scene "${pack}" STREET --lens 8mm)
m44_step(2 "--to 99: scene STREET ends at frame 12" scene "${pack}" STREET --to 99)
m44_step(1 "SCENE NOSUCH" scene "${pack}" NOSUCH)
