# One command line of m44 and what it must answer, exactly: the exit code (EXIT), stdout
# (STDOUT) and stderr (STDERR), with \n for a newline; USAGE=SUB appends to the stderr expected
# the usage lines `m44 SUB --help` prints, as a usage error does after its message.
#   -DM44=... -DARGS="lib;ls" -DEXIT=2 -DSTDERR="m44 lib ls: needs PACK\n" -DUSAGE=lib
cmake_minimum_required(VERSION 3.25) # quoted words are words (CMP0054), not variables
execute_process(COMMAND "${M44}" ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
string(REPLACE "\\n" "\n" want_out "${STDOUT}")
string(REPLACE "\\n" "\n" want_err "${STDERR}")
if(USAGE)
  execute_process(COMMAND "${M44}" ${USAGE} --help OUTPUT_VARIABLE help)
  string(FIND "${help}" "\n\n" end)
  string(SUBSTRING "${help}" 0 ${end} usage)
  string(APPEND want_err "${usage}\n")
endif()
string(REPLACE ";" " " line "m44 ${ARGS}")
if(NOT rc STREQUAL "${EXIT}")
  message(FATAL_ERROR "${line}: exit ${rc}, not ${EXIT}\nstdout:\n${out}\nstderr:\n${err}")
endif()
if(NOT out STREQUAL want_out)
  message(FATAL_ERROR "${line}: stdout is\n${out}\nnot\n${want_out}")
endif()
if(NOT err STREQUAL want_err)
  message(FATAL_ERROR "${line}: stderr is\n${err}\nnot\n${want_err}")
endif()
message(STATUS "${line}: exit ${rc}")
