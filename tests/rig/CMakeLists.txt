add_test(NAME Rig.held_rotor_obeys_similarity_and_gives_positive_K_T_and_K_A COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/rig_test.sh)
set_tests_properties(Rig.held_rotor_obeys_similarity_and_gives_positive_K_T_and_K_A PROPERTIES
  ENVIRONMENT "FLIGHT_BUILD_DIR=${PROJECT_BINARY_DIR}" TIMEOUT 300)

# The settling estimator (resolved/settling.hpp) on synthetic revolution means.
add_executable(rig_settling_tests settling_test.cpp)
target_link_libraries(rig_settling_tests PRIVATE fluid_resolved GTest::gtest_main)
flight_warnings(rig_settling_tests)
gtest_discover_tests(rig_settling_tests DISCOVERY_TIMEOUT 60)
