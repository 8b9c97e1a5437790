# The multi-axis sliding mesh (issue 4 item 4): uniform flow preserved with zones spinning at
# different speeds and senses, conservation in a closed box, a smooth field across the
# interfaces, and the overlap pieces tiling the interface faces.
# And the resolved flow's fluid sub-steps per bus step on those zone files (issue 10 item 4), and
# its loads split (total, blades and hub in one pass over the walls).
add_executable(cfd_sliding_tests sliding_mesh_test.cpp sliding_parts_test.cpp resolved_sub_steps_test.cpp
  load_split_test.cpp)
target_link_libraries(cfd_sliding_tests PRIVATE fluid_cfd fluid_geometry fluid_resolved cfd_test_meshes GTest::gtest_main)
target_include_directories(cfd_sliding_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/cfd)  # solver_checks.hpp
target_compile_definitions(cfd_sliding_tests PRIVATE CFD_SLIDING_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  CFD_SLIDING_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}" FLIGHT_VEHICLES_DIR="${CMAKE_SOURCE_DIR}/vehicles"
  FLIGHT_SCENARIOS_DIR="${CMAKE_SOURCE_DIR}/scenarios")
flight_warnings(cfd_sliding_tests)
# Gmsh keeps global state: one test process at a time meshes (each test is its own process).
gtest_discover_tests(cfd_sliding_tests DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 170 ENVIRONMENT OMP_NUM_THREADS=1)
