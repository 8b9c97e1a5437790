# common_tests: the configuration reader, the vehicle file and its mass properties, the
# progress lines (flight/progress.hpp).
add_executable(common_tests
  config_error_expectation.hpp
  solid_geometry.hpp
  json_config_test.cpp
  mass_properties_test.cpp
  progress_test.cpp
  rotor_plant_test.cpp
  vehicle_file_test.cpp)
target_link_libraries(common_tests PRIVATE flight_common GTest::gtest_main)
target_compile_definitions(common_tests PRIVATE FLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
flight_warnings(common_tests)
gtest_discover_tests(common_tests)
