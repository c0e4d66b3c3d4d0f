# A command given bad input must fail (exit 1) with a message naming the place (EXPECT, a regular
# expression) and leave the output file that was there before untouched.
#   -DM44=... -DWORK=dir -DARGS="deck;punch;bad.deck;@OUT@" -DEXPECT="card 3"
set(out "${WORK}/kept-${NAME}.out")
file(WRITE "${out}" "EARLIER OUTPUT")
string(REPLACE "@OUT@" "${out}" args "${ARGS}")
execute_process(COMMAND "${M44}" ${args}
                RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
if(NOT rc EQUAL 1)
  message(FATAL_ERROR "the command exited ${rc} on bad input, not 1 (its input refused)")
endif()
if(NOT err MATCHES "${EXPECT}")
  message(FATAL_ERROR "the error does not name the place (${EXPECT}): ${err}")
endif()
file(READ "${out}" kept)
if(NOT kept STREQUAL "EARLIER OUTPUT")
  message(FATAL_ERROR "the earlier output was changed: ${kept}")
endif()
message(STATUS "refused: ${err}")
