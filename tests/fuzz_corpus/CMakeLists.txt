# The fuzz corpus as regression tests (issue 6 item 3): every input deploy/fuzz.sh kept in
# fuzz/corpus/ (including the regression-* inputs of fixed crashes) replayed through the MCAP
# reader and the JSON loaders, built with the project's compiler and no sanitizer.
add_executable(fuzz_corpus_tests fuzz_corpus_test.cpp)
target_include_directories(fuzz_corpus_tests PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
target_link_libraries(fuzz_corpus_tests PRIVATE flight_mcap flight_common autopilot_core GTest::gtest_main)
target_compile_definitions(fuzz_corpus_tests PRIVATE FLIGHT_FUZZ_CORPUS_DIR="${PROJECT_SOURCE_DIR}/fuzz/corpus")
flight_warnings(fuzz_corpus_tests)
gtest_discover_tests(fuzz_corpus_tests)

# The bugs fuzzing found, one test each (own executable: it counts allocations in operator new).
add_executable(fuzz_findings_tests fuzz_findings_test.cpp)
target_link_libraries(fuzz_findings_tests PRIVATE flight_mcap flight_common GTest::gtest_main)
target_compile_definitions(fuzz_findings_tests PRIVATE FLIGHT_FUZZ_CORPUS_DIR="${PROJECT_SOURCE_DIR}/fuzz/corpus")
flight_warnings(fuzz_findings_tests)
gtest_discover_tests(fuzz_findings_tests)

# replay and flight_report, the programs, on damaged recordings (see the script).
add_executable(make_test_recording make_test_recording.cpp)
target_link_libraries(make_test_recording PRIVATE flight_mcap flight_messages)
flight_warnings(make_test_recording)
add_test(NAME FuzzCorpus.replay_and_report_refuse_damaged_recordings_naming_the_file
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/damaged_recording_test.sh)
set_tests_properties(FuzzCorpus.replay_and_report_refuse_damaged_recordings_naming_the_file PROPERTIES
  ENVIRONMENT "FLIGHT_BUILD_DIR=${PROJECT_BINARY_DIR};MAKE_RECORDING=$<TARGET_FILE:make_test_recording>"
  TIMEOUT 120)
