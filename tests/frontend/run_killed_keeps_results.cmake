# Issue 16: `m44 run --out DIR` deleted DIR's film/, faces/ and pack before it began, so a killed
# run lost the previous results. Now a run makes its results in DIR/.partial and replaces the old
# ones only when it has finished. The kill comes at the worst moment, just before the results
# are replaced (M44_TEST_KILL_BEFORE_PUBLISH=1 sends the process SIGKILL there).
#   -DM44=path of m44, -DWORK=a scratch directory.
file(REMOVE_RECURSE "${WORK}")
execute_process(COMMAND "${M44}" run --no-film --out "${WORK}" RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the first run exited ${rc}")
endif()
file(READ "${WORK}/report.txt" first)
file(SHA256 "${WORK}/anim01.2314" first_pack)
# The second run differs (every 2nd frame shown), and is killed before it publishes.
execute_process(COMMAND ${CMAKE_COMMAND} -E env M44_TEST_KILL_BEFORE_PUBLISH=1
                        "${M44}" run --no-film --every 2 --out "${WORK}"
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
if(rc EQUAL 0)
  message(FATAL_ERROR "the killed run exited 0")
endif()
file(READ "${WORK}/report.txt" kept)
file(SHA256 "${WORK}/anim01.2314" kept_pack)
if(NOT kept STREQUAL first OR NOT kept_pack STREQUAL first_pack)
  message(FATAL_ERROR "the killed run changed the earlier results")
endif()
if(NOT EXISTS "${WORK}/.partial/report.txt")
  message(FATAL_ERROR "the killed run's results are not in .partial")
endif()
# A run that finishes replaces them, and takes what the killed run left with it.
execute_process(COMMAND "${M44}" run --no-film --every 2 --out "${WORK}" RESULT_VARIABLE rc
                OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the third run exited ${rc}")
endif()
file(READ "${WORK}/report.txt" third)
if(third STREQUAL first)
  message(FATAL_ERROR "the finished run did not replace the results")
endif()
if(EXISTS "${WORK}/.partial")
  message(FATAL_ERROR "the finished run left .partial behind")
endif()
message(STATUS "a killed run keeps the earlier results; a finished one replaces them")
