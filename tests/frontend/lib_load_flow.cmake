# The librarian's whole flow on a fresh pack, through the m44 binary: pack init, lib format,
# lib load of the shipped MAN and WOMAN deck with its core map drawn, lib ls and lib dump.
# -DM44=path of m44, -DDECK=the deck, -DWORK=a scratch directory.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(pack "${WORK}/anim01.2314")

function(m44_step expect)
  execute_process(COMMAND "${M44}" ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "m44 ${ARGN} exited ${rc}:\n${out}\n${err}")
  endif()
  string(FIND "${out}" "${expect}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "m44 ${ARGN}: no '${expect}' in:\n${out}")
  endif()
  message(STATUS "m44 ${ARGN}: ok")
endfunction()

m44_step("volume ANIM01 written" pack init "${pack}" ANIM01)
m44_step("ANIM.SEQ.LIB" lib format "${pack}")
m44_step("36 ITEMS STORED" lib load "${pack}" "${DECK}" --core-map "${WORK}/core.png")
if(NOT EXISTS "${WORK}/core.png")
  message(FATAL_ERROR "the core map was not drawn")
endif()
m44_step("MAN.TRUNK" lib ls "${pack}" UPIC)
m44_step("RUN" lib ls "${pack}" SEQ)
m44_step("SPST" lib dump "${pack}" SEQ RUN)
# A second load of the same deck is refused, and stores nothing.
execute_process(COMMAND "${M44}" lib load "${pack}" "${DECK}" RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "loading the deck twice was not refused:\n${out}")
endif()
# The reason is on stderr (issue 16: it went to stdout only), naming the deck.
string(FIND "${err}" "m44 lib load: ${DECK}: " at)
string(FIND "${err}" "ALREADY IN THE LIBRARY" why)
if(at EQUAL -1 OR why EQUAL -1)
  message(FATAL_ERROR "the second load did not say why on stderr:\n${out}\n${err}")
endif()
