# dynamics_bench: cost of one rigid-body step and the sd03 mass properties, as JSON lines.
add_executable(dynamics_bench dynamics_bench.cpp)
target_link_libraries(dynamics_bench PRIVATE dynamics_core flight_common)
target_compile_definitions(dynamics_bench PRIVATE FLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
flight_warnings(dynamics_bench)
