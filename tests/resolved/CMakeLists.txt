# The resolved flow's own files: the flow checkpoint (bit-exact round trip, refusals, full disk).
add_executable(resolved_tests flow_checkpoint_test.cpp)
target_link_libraries(resolved_tests PRIVATE fluid_resolved GTest::gtest_main)
target_include_directories(resolved_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support/include)
flight_warnings(resolved_tests)
gtest_discover_tests(resolved_tests)

# The airframe's loads per component and the steady criterion (resolved/airframe_components.hpp).
add_executable(resolved_airframe_tests airframe_components_test.cpp)
target_link_libraries(resolved_airframe_tests PRIVATE fluid_resolved GTest::gtest_main)
target_compile_definitions(resolved_airframe_tests PRIVATE FLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
flight_warnings(resolved_airframe_tests)
gtest_discover_tests(resolved_airframe_tests)
