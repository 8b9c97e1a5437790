# Verification of the Euler numerics (issue 3 item 5): unit tests of the flux, boundaries and
# limiters, and solver tests against exact solutions and conservation laws on small meshes.
add_executable(cfd_numerics_tests
  exact_solutions.cpp
  flux_and_boundary_test.cpp
  exact_solutions_test.cpp
  solver_verification_test.cpp
  sphere_potential_flow_test.cpp
  snapshot_test.cpp
  moving_domain_test.cpp
  lusgs_test.cpp
  implicit_solver_test.cpp
  variable_step_test.cpp)
target_link_libraries(cfd_numerics_tests PRIVATE fluid_cfd cfd_test_meshes GTest::gtest_main)
target_compile_definitions(cfd_numerics_tests PRIVATE CFD_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
flight_warnings(cfd_numerics_tests)
# Small meshes: one thread each (tests that compare thread counts set them themselves), so
# that ctest -j2 runs two tests side by side without oversubscribing the cores.
gtest_discover_tests(cfd_numerics_tests DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 170 ENVIRONMENT OMP_NUM_THREADS=1)
