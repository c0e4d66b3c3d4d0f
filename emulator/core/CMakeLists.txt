add_library(m44_core STATIC scheduler.cpp state_archive.cpp host_file.cpp time_text.cpp)
target_include_directories(m44_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(m44_core PUBLIC cxx_std_20)
