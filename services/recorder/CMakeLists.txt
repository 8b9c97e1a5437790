# recorder: the flight's observers. analysis/ is the numerics of the paper's figures and
# numbers; monitor/ writes history.csv and summary.json and shows progress (the MCAP
# recorder of issue 5 joins here).
add_library(flight_analysis STATIC analysis/src/flight_summary.cpp)
target_include_directories(flight_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/analysis/include)
target_link_libraries(flight_analysis PUBLIC Eigen3::Eigen)
flight_warnings(flight_analysis)

add_library(flight_monitor_lib STATIC monitor/flight_log.cpp)
target_include_directories(flight_monitor_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/monitor)
target_link_libraries(flight_monitor_lib PUBLIC flight_service flight_analysis flight_common)
flight_warnings(flight_monitor_lib)

add_executable(flight_monitor monitor/main.cpp)
target_link_libraries(flight_monitor PRIVATE flight_monitor_lib)
flight_warnings(flight_monitor)
