# Mesh layer benchmark: meshes ../shared/bench/body_sphere.geo (g = 0.145) in process.
add_executable(cfd_mesh_bench mesh_bench.cpp)
target_link_libraries(cfd_mesh_bench PRIVATE fluid_cfd)
target_compile_definitions(cfd_mesh_bench PRIVATE
  CFD_MESH_BENCH_GEO="${CMAKE_CURRENT_SOURCE_DIR}/../../../shared/bench/body_sphere.geo")
flight_warnings(cfd_mesh_bench)
