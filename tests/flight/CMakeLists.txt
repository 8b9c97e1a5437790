# Flight tests: the services as separate processes over real DDS, launched by deploy/flight.sh.
# Each test has its own DDS domain id and output folder.
set(flight_test ${CMAKE_CURRENT_SOURCE_DIR}/flight_test.sh)
foreach(case turn_bemt_radius_matches_theory same_flight_twice_gives_identical_history
             mixed_vendors_match_fastdds_bit_for_bit killed_fluid_stops_the_flight_naming_it
             cyclone_only_flight_completes external_c_autopilot_flies_the_turn
             ctrl_c_stops_every_role_with_130_and_keeps_the_flight
             sigterm_to_supervised_flight_sh_stops_it_with_143_and_no_restart
             sigint_to_dynamics_alone_ends_the_flight_cleanly_with_130
             full_disk_stops_the_flight_naming_the_file concurrent_flights_never_cross
             plain_output_shows_the_phases_and_ends_with_the_summary_and_its_paths
             resolved_plain_output_shows_the_mesh_and_spin_up_progress_before_the_flight)
  add_test(NAME Flight.${case} COMMAND bash ${flight_test} ${case})
  set_tests_properties(Flight.${case} PROPERTIES
    ENVIRONMENT "FLIGHT_BUILD_DIR=${PROJECT_BINARY_DIR}" TIMEOUT 300)
endforeach()
# A tiny mesh made and flown (about 3 minutes on two loaded cores).
set_tests_properties(Flight.resolved_plain_output_shows_the_mesh_and_spin_up_progress_before_the_flight PROPERTIES TIMEOUT 600)
# These fly together on two cores; keep each one's wall time apart from the others'.
set_tests_properties(Flight.turn_bemt_radius_matches_theory PROPERTIES RUN_SERIAL TRUE)
