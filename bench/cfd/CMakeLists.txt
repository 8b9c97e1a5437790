# Solver benchmark (issue 3 item 6): pseudo-time iterations of the Euler solver on
# body_sphere.geo meshed with g = 0.145, for 1 and 2 threads; one JSON line per figure.
add_executable(bench_solver bench_solver.cpp)
target_link_libraries(bench_solver PRIVATE fluid_cfd)
target_compile_definitions(bench_solver PRIVATE
  BENCH_GEO_FILE="${CMAKE_SOURCE_DIR}/../shared/bench/body_sphere.geo")
flight_warnings(bench_solver)
