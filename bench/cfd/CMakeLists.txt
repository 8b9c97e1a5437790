# Solver benchmark (issue 3 item 6): pseudo-time iterations of the Euler solver on
# body_sphere.geo meshed with g = 0.145, for 1 and 2 threads; one JSON line per figure.
add_executable(bench_solver bench_solver.cpp)
target_link_libraries(bench_solver PRIVATE fluid_cfd)
target_compile_definitions(bench_solver PRIVATE
  BENCH_GEO_FILE="${CMAKE_SOURCE_DIR}/../shared/bench/body_sphere.geo")
flight_warnings(bench_solver)

# The low-Mach sphere study (issue 10 item 1; README "Resolved CFD"): not run by bench.sh.
add_executable(sphere_low_mach_study sphere_low_mach_study.cpp)
target_link_libraries(sphere_low_mach_study PRIVATE fluid_cfd CLI11::CLI11)
target_include_directories(sphere_low_mach_study PRIVATE ${CMAKE_SOURCE_DIR}/tests/cfd)
target_compile_definitions(sphere_low_mach_study PRIVATE
  CFD_SPHERE_GEO_FILE="${CMAKE_SOURCE_DIR}/tests/cfd/sphere_far_field.geo")
flight_warnings(sphere_low_mach_study)

# The airframe drag study (issue 10 item 6; README "Resolved CFD"; airframe_drag_study.sh): not
# run by bench.sh.
add_executable(airframe_drag airframe_drag.cpp)
target_link_libraries(airframe_drag PRIVATE fluid_resolved flight_common CLI11::CLI11)
target_compile_definitions(airframe_drag PRIVATE FLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
flight_warnings(airframe_drag)
