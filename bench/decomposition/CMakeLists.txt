# decomposition_bench (issue 11 item 6): METIS decompositions of a vehicle's zone meshes into
# many parts, their halo and interface loads, and the projected wall time on a cluster.
add_executable(decomposition_bench decomposition_bench.cpp)
target_link_libraries(decomposition_bench PRIVATE fluid_resolved CLI11::CLI11)
target_compile_definitions(decomposition_bench PRIVATE FLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
flight_warnings(decomposition_bench)
# decomposed_step_bench (issue 11 item 6): the resolved fluid's step over MPI ranks, timed, to
# compare ranks against threads on this machine (run under mpirun).
add_executable(decomposed_step_bench decomposed_step_bench.cpp)
target_link_libraries(decomposed_step_bench PRIVATE fluid_resolved fluid_cfd_parallel CLI11::CLI11)
target_compile_definitions(decomposed_step_bench PRIVATE FLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
flight_warnings(decomposed_step_bench)
