# Issue 16: `m44 display` took a 9,000-byte buffer image although its message says 1 to 8,192.
# Such an image is refused naming the file and the limit, and so is one over a 4K buffer.
#   -DM44=path of m44, -DWORK=a scratch directory.
file(MAKE_DIRECTORY "${WORK}")
string(REPEAT "A" 9000 big)
file(WRITE "${WORK}/nine_thousand.buf" "${big}")
execute_process(COMMAND "${M44}" display "${WORK}/nine_thousand.buf"
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT err MATCHES "nine_thousand.buf: 9000 bytes; a buffer image has 1 to 8192 bytes")
  message(FATAL_ERROR "a 9000-byte image: exit ${rc}, ${err}")
endif()
string(REPEAT "A" 4098 over)
file(WRITE "${WORK}/over_4k.buf" "${over}")
execute_process(COMMAND "${M44}" display --buffer 4K "${WORK}/over_4k.buf"
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT err MATCHES "over_4k.buf: 4098 bytes; a buffer image has 1 to 4096 bytes")
  message(FATAL_ERROR "a 4098-byte image on a 4K buffer: exit ${rc}, ${err}")
endif()
message(STATUS "refused: ${err}")
