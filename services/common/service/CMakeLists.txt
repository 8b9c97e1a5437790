# flight_service: what every service main shares (flags, error handling, stats).
add_library(flight_service STATIC src/service.cpp src/checkpoint.cpp)
target_include_directories(flight_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(flight_service PUBLIC flight_bus flight_common CLI11::CLI11)
target_compile_definitions(flight_service PRIVATE FLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
flight_warnings(flight_service)
