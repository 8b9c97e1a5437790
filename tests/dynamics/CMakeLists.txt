# dynamics_tests: the rigid body against exact solutions and conservation laws.
add_executable(dynamics_tests rigid_body_test.cpp)
target_link_libraries(dynamics_tests PRIVATE dynamics_core GTest::gtest_main)
flight_warnings(dynamics_tests)
gtest_discover_tests(dynamics_tests)
