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
