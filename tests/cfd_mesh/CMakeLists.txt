# Mesh layer of the Euler solver: builder, checks, renumbering, Gmsh reader, VTU output.
add_executable(cfd_mesh_tests
  mesh_builder_test.cpp
  mesh_check_test.cpp
  renumber_test.cpp
  gmsh_reader_test.cpp
  vtu_writer_test.cpp
  partition_test.cpp)
target_link_libraries(cfd_mesh_tests PRIVATE fluid_cfd cfd_test_meshes GTest::gtest_main)
target_compile_definitions(cfd_mesh_tests PRIVATE CFD_MESH_TEST_GEO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/geo"
  CFD_MESH_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
flight_warnings(cfd_mesh_tests)
gtest_discover_tests(cfd_mesh_tests DISCOVERY_TIMEOUT 60)
