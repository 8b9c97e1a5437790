# The autopilot library's suite: each loop against the linear model it was tuned on, the
# anti-windup, the X8 mixer's moments, the flight-plan phases, the config errors, and a
# closed-loop turn on a rigid-body model.
file(GLOB autopilot_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(autopilot_tests ${autopilot_test_sources})
target_link_libraries(autopilot_tests PRIVATE autopilot_core GTest::gtest_main)
target_compile_definitions(autopilot_tests PRIVATE
  FLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
flight_warnings(autopilot_tests)
gtest_discover_tests(autopilot_tests DISCOVERY_TIMEOUT 60)
