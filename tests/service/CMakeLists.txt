# service_tests: what every service shares (checkpoints, files written on a full disk).
add_executable(service_tests checkpoint_test.cpp atomic_write_test.cpp)
target_link_libraries(service_tests PRIVATE flight_service GTest::gtest_main)
target_include_directories(service_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support/include)
flight_warnings(service_tests)
gtest_discover_tests(service_tests)

# Flags and files refused before a flight starts (flags_test.sh): every service and flight.sh.
set(flags_test ${CMAKE_CURRENT_SOURCE_DIR}/flags_test.sh)
foreach(case end_time_nan_inf_negative_zero_and_beyond_3600_s_refused_by_every_service
             timeouts_that_are_not_finite_positive_seconds_refused
             bad_scenario_refused_by_every_service_naming_file_and_key
             override_gain_outside_its_range_refused_naming_file_and_key
             override_gain_of_the_wrong_sign_refused_and_one_in_range_accepted
             autopilot_without_a_rotor_plant_file_refused_saying_how_to_make_one
             flight_sh_refuses_bad_flags_and_files_before_starting_anyone
             stop_signal_before_the_flight_began_ends_each_service_with_128_plus_the_signal)
  add_test(NAME Flags.${case} COMMAND bash ${flags_test} ${case})
  set_tests_properties(Flags.${case} PROPERTIES ENVIRONMENT "FLIGHT_BUILD_DIR=${PROJECT_BINARY_DIR}" TIMEOUT 120)
endforeach()
