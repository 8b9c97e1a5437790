# fastddsgen and idlc both generate a header named flight.h, so the two conformance suites
# are separate executables.
add_executable(bus_tests bus_test.cpp cyclone_conformance_test.cpp)
target_link_libraries(bus_tests PRIVATE flight_bus flight_idl_cyclone CycloneDDS::ddsc GTest::gtest_main)
flight_warnings(bus_tests)
gtest_discover_tests(bus_tests DISCOVERY_TIMEOUT 30)

add_executable(cdr_fastdds_tests cdr_conformance_test.cpp)
target_link_libraries(cdr_fastdds_tests PRIVATE flight_messages flight_idl_fastdds GTest::gtest_main)
flight_warnings(cdr_fastdds_tests)
gtest_discover_tests(cdr_fastdds_tests DISCOVERY_TIMEOUT 30)

# A reader process that the StepWriter tests stop and resume.
add_executable(step_peer step_peer.cpp)
target_link_libraries(step_peer PRIVATE flight_bus)
flight_warnings(step_peer)
add_executable(step_writer_tests step_writer_test.cpp)
target_link_libraries(step_writer_tests PRIVATE flight_bus GTest::gtest_main)
target_compile_definitions(step_writer_tests PRIVATE STEP_PEER="$<TARGET_FILE:step_peer>")
add_dependencies(step_writer_tests step_peer)
flight_warnings(step_writer_tests)
gtest_discover_tests(step_writer_tests DISCOVERY_TIMEOUT 30)

# The hop-by-hop breakdown of bench/lockstep against traces whose segments are known.
add_test(NAME Bus.trace_report_splits_a_step_into_its_hops
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/trace_report_test.py
                 ${PROJECT_SOURCE_DIR}/bench/lockstep/trace_report.py)
