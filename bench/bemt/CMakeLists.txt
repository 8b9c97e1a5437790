add_executable(bemt_bench bemt_bench.cpp)
target_link_libraries(bemt_bench PRIVATE fluid_bemt)
flight_warnings(bemt_bench)
target_compile_definitions(bemt_bench PRIVATE FLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
