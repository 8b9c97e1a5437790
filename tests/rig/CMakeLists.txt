add_test(NAME Rig.held_rotor_obeys_similarity_and_gives_positive_K_T_and_K_A COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/rig_test.sh)
set_tests_properties(Rig.held_rotor_obeys_similarity_and_gives_positive_K_T_and_K_A PROPERTIES
  ENVIRONMENT "FLIGHT_BUILD_DIR=${PROJECT_BINARY_DIR}" TIMEOUT 900)

# The settling estimator and the revolution means (resolved/settling.hpp) on synthetic signals.
add_executable(rig_settling_tests settling_test.cpp revolution_means_test.cpp)
target_link_libraries(rig_settling_tests PRIVATE fluid_resolved GTest::gtest_main)
flight_warnings(rig_settling_tests)
gtest_discover_tests(rig_settling_tests DISCOVERY_TIMEOUT 60)

# Resolved-flow tests that mesh a tiny vehicle with flight_mesh first (resolved/resolved_flow.hpp).
function(add_rig_mesh_tests name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE fluid_resolved flight_common GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE FLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FLIGHT_MESH_TOOL="$<TARGET_FILE:flight_mesh>")
  add_dependencies(${name} flight_mesh)
  flight_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 ENVIRONMENT OMP_NUM_THREADS=1)
endfunction()
# The release spin-up's settling hold.
add_rig_mesh_tests(rig_spin_up_tests spin_up_test.cpp)
# The stopped-rotor steady flow and the airframe's faces.
add_rig_mesh_tests(rig_steady_airframe_tests steady_airframe_test.cpp)
