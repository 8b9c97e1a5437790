add_executable(bench_resolved bench_resolved.cpp)
target_link_libraries(bench_resolved PRIVATE fluid_service)
target_compile_definitions(bench_resolved PRIVATE FLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
flight_warnings(bench_resolved)
