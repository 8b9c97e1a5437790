add_executable(lockstep_tests lockstep_test.cpp inproc_flight_test.cpp)
target_link_libraries(lockstep_tests PRIVATE flight_bus dynamics_service autopilot_service
                      fluid_service flight_monitor_lib GTest::gtest_main)
target_compile_definitions(lockstep_tests PRIVATE FLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
flight_warnings(lockstep_tests)
gtest_discover_tests(lockstep_tests DISCOVERY_TIMEOUT 30)
