# Flight report suite: one full bemt turn flown by deploy/flight.sh (the fixture, DDS domain
# 165), whose report/ is checked against the monitor's live summary, for its figures, and for
# flight_report's errors on damaged input.
set(report_test ${CMAKE_CURRENT_SOURCE_DIR}/report_test.sh)
set(report_flight ${CMAKE_CURRENT_BINARY_DIR}/turn_flight)
add_test(NAME Report.fly_turn COMMAND bash ${report_test} fly_turn ${report_flight})
set_tests_properties(Report.fly_turn PROPERTIES FIXTURES_SETUP report_turn
  ENVIRONMENT "FLIGHT_BUILD_DIR=${PROJECT_BINARY_DIR}" TIMEOUT 300)
foreach(case report_radius_equals_monitor_radius report_figures_are_png_files
             report_draws_fig6b_from_the_recorded_flight report_fails_naming_a_damaged_recording)
  add_test(NAME Report.${case} COMMAND bash ${report_test} ${case} ${report_flight})
  set_tests_properties(Report.${case} PROPERTIES FIXTURES_REQUIRED report_turn
    ENVIRONMENT "FLIGHT_BUILD_DIR=${PROJECT_BINARY_DIR}" TIMEOUT 120)
endforeach()

add_executable(flight_report_tests flight_report_test.cpp)
target_link_libraries(flight_report_tests PRIVATE flight_report_lib flight_mcap GTest::gtest_main)
target_compile_definitions(flight_report_tests PRIVATE
  FLIGHT_REPORT_PAPER_TABLE="${PROJECT_SOURCE_DIR}/services/recorder/report/data/paper_table.json")
flight_warnings(flight_report_tests)
gtest_discover_tests(flight_report_tests)

# One flight, one radius (issue 15): the monitor and the report on the same messages.
add_executable(one_radius_tests one_radius_test.cpp)
target_link_libraries(one_radius_tests PRIVATE flight_monitor_lib flight_recorder_lib flight_report_lib flight_log
                      GTest::gtest_main)
target_compile_definitions(one_radius_tests PRIVATE FLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
flight_warnings(one_radius_tests)
gtest_discover_tests(one_radius_tests)

# The turn's force balance on a synthetic history with known forces (issue 12).
add_executable(turn_forces_tests turn_forces_test.cpp)
target_link_libraries(turn_forces_tests PRIVATE flight_analysis flight_common GTest::gtest_main)
flight_warnings(turn_forces_tests)
gtest_discover_tests(turn_forces_tests)
