# service_tests: what every service shares (checkpoints).
add_executable(service_tests checkpoint_test.cpp)
target_link_libraries(service_tests PRIVATE flight_service GTest::gtest_main)
flight_warnings(service_tests)
gtest_discover_tests(service_tests)
