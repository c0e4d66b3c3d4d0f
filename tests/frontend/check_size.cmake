# Fails unless FILE exists and holds exactly BYTES bytes.
if(NOT EXISTS "${FILE}")
  message(FATAL_ERROR "${FILE} was not built")
endif()
file(SIZE "${FILE}" size)
if(NOT size EQUAL BYTES)
  message(FATAL_ERROR "${FILE} holds ${size} bytes, expected ${BYTES}")
endif()
message(STATUS "${FILE}: ${size} bytes")
