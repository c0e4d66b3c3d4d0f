# The dataset services online: the OS/360 volume code through channel programs to a 2314.
add_executable(dataset_tests channel_volume_store_test.cpp dataset_services_test.cpp
               pack_segment_library_test.cpp)
target_link_libraries(dataset_tests PRIVATE m44_datasets m44_jobs GTest::gtest_main)
gtest_discover_tests(dataset_tests PROPERTIES LABELS datasets DISCOVERY_TIMEOUT 120)
