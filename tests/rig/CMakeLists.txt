add_test(NAME Rig.held_rotor_obeys_similarity_and_gives_positive_K_T_and_K_A COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/rig_test.sh)
set_tests_properties(Rig.held_rotor_obeys_similarity_and_gives_positive_K_T_and_K_A PROPERTIES
  ENVIRONMENT "FLIGHT_BUILD_DIR=${PROJECT_BINARY_DIR}" TIMEOUT 900)

# The settling estimator and the revolution means (resolved/settling.hpp) on synthetic signals.
add_executable(rig_settling_tests settling_test.cpp revolution_means_test.cpp)
target_link_libraries(rig_settling_tests PRIVATE fluid_resolved GTest::gtest_main)
flight_warnings(rig_settling_tests)
gtest_discover_tests(rig_settling_tests DISCOVERY_TIMEOUT 60)

# The release spin-up's settling hold on a tiny mesh (resolved/resolved_flow.hpp).
add_executable(rig_spin_up_tests spin_up_test.cpp)
target_link_libraries(rig_spin_up_tests PRIVATE fluid_resolved flight_common GTest::gtest_main)
target_compile_definitions(rig_spin_up_tests PRIVATE FLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FLIGHT_MESH_TOOL="$<TARGET_FILE:flight_mesh>")
add_dependencies(rig_spin_up_tests flight_mesh)
flight_warnings(rig_spin_up_tests)
gtest_discover_tests(rig_spin_up_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 ENVIRONMENT OMP_NUM_THREADS=1)

# The stopped-rotor steady flow and the airframe's faces on a tiny test vehicle (resolved/resolved_flow.hpp).
add_executable(rig_steady_airframe_tests steady_airframe_test.cpp)
target_link_libraries(rig_steady_airframe_tests PRIVATE fluid_resolved flight_common GTest::gtest_main)
target_compile_definitions(rig_steady_airframe_tests PRIVATE FLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FLIGHT_MESH_TOOL="$<TARGET_FILE:flight_mesh>")
add_dependencies(rig_steady_airframe_tests flight_mesh)
flight_warnings(rig_steady_airframe_tests)
gtest_discover_tests(rig_steady_airframe_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 ENVIRONMENT OMP_NUM_THREADS=1)
