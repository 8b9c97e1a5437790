# Recorder suite: the MCAP library (unit tests), and flights recorded, replayed, killed and
# recovered, checked with Foxglove's JavaScript readers (record_test.sh, DDS domains 150-159).
find_package(ZLIB REQUIRED)
add_executable(mcap_tests mcap_test.cpp)
target_link_libraries(mcap_tests PRIVATE flight_mcap GTest::gtest_main ZLIB::ZLIB ${ZSTD_LIBRARY})
target_include_directories(mcap_tests PRIVATE ${ZSTD_INCLUDE_DIR})
flight_warnings(mcap_tests)
gtest_discover_tests(mcap_tests)

add_executable(recorder_tests recorder_test.cpp)
target_link_libraries(recorder_tests PRIVATE flight_recorder_lib flight_replay_lib GTest::gtest_main)
flight_warnings(recorder_tests)
gtest_discover_tests(recorder_tests)

set(record_test ${CMAKE_CURRENT_SOURCE_DIR}/record_test.sh)
foreach(case recorded_flight_counts_and_values_match_history replay_into_second_recorder_holds_same_messages
             killed_recorder_is_recovered_and_accepted_by_js_reader
             supervised_flight_survives_kill_9_of_each_role
             resolved_fidelity_flies_in_lockstep_on_a_tiny_mesh)
  add_test(NAME Recorder.${case} COMMAND bash ${record_test} ${case})
  set_tests_properties(Recorder.${case} PROPERTIES
    ENVIRONMENT "FLIGHT_BUILD_DIR=${PROJECT_BINARY_DIR}" TIMEOUT 300 SKIP_RETURN_CODE 77)
endforeach()

# Observers that are stopped or slow lose no step (issue 16 item 1): a reader process that takes
# its messages slowly, for record_test.sh.
add_executable(slow_observer slow_observer.cpp)
target_link_libraries(slow_observer PRIVATE flight_bus)
flight_warnings(slow_observer)
foreach(vendor fastdds cyclone)
  add_test(NAME Recorder.observer_stopped_or_slowed_loses_no_step_${vendor}
           COMMAND bash ${record_test} observer_stopped_or_slowed_loses_no_step ${vendor})
  set_tests_properties(Recorder.observer_stopped_or_slowed_loses_no_step_${vendor} PROPERTIES
    ENVIRONMENT "FLIGHT_BUILD_DIR=${PROJECT_BINARY_DIR};SLOW_OBSERVER=$<TARGET_FILE:slow_observer>"
    TIMEOUT 300 SKIP_RETURN_CODE 77)
endforeach()
