# decomposition_bench (issue 11 item 6): METIS decompositions of a vehicle's zone meshes into
# many parts, their halo and interface loads, and the projected wall time on a cluster.
add_executable(decomposition_bench decomposition_bench.cpp)
target_link_libraries(decomposition_bench PRIVATE fluid_resolved CLI11::CLI11)
target_compile_definitions(decomposition_bench PRIVATE FLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
flight_warnings(decomposition_bench)
