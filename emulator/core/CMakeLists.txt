# The clock (integer nanoseconds), the scheduler and event loop, snapshots, host errors and files.
m44_library(m44_core SOURCES scheduler.cpp state_archive.cpp host_file.cpp time_text.cpp)
