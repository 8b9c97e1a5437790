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

# MCAP recorder and replay (issue 5): mcap/ is the file format (no DDS), recorder/ and
# replay/ wire the bus to it.
find_package(ZLIB REQUIRED)
find_library(ZSTD_LIBRARY zstd REQUIRED)
find_path(ZSTD_INCLUDE_DIR zstd.h REQUIRED)
add_library(flight_mcap STATIC mcap/src/crc32.cpp mcap/src/writer.cpp mcap/src/reader.cpp)
target_include_directories(flight_mcap PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/mcap/include
                                       PRIVATE ${ZSTD_INCLUDE_DIR})
target_link_libraries(flight_mcap PRIVATE ${ZSTD_LIBRARY} ZLIB::ZLIB)
flight_warnings(flight_mcap)

add_library(flight_recorder_lib STATIC recorder/recorder.cpp recorder/topics_mcap.cpp)
target_include_directories(flight_recorder_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/recorder)
target_link_libraries(flight_recorder_lib PUBLIC flight_mcap flight_service)
flight_warnings(flight_recorder_lib)

add_executable(recorder recorder/main.cpp)
target_link_libraries(recorder PRIVATE flight_recorder_lib)
flight_warnings(recorder)

add_library(flight_replay_lib STATIC replay/replay.cpp)
target_include_directories(flight_replay_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/replay)
target_link_libraries(flight_replay_lib PUBLIC flight_recorder_lib)
flight_warnings(flight_replay_lib)

add_executable(replay replay/main.cpp)
target_link_libraries(replay PRIVATE flight_replay_lib)
flight_warnings(replay)

# Flight report (issue 5 item 4): the paper's figures and numbers from a recording.
add_library(flight_report_lib STATIC report/flight_report.cpp)
target_include_directories(flight_report_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/report)
target_link_libraries(flight_report_lib PUBLIC flight_mcap flight_monitor_lib flight_analysis flight_messages)
flight_warnings(flight_report_lib)

add_executable(flight_report report/main.cpp)
target_link_libraries(flight_report PRIVATE flight_report_lib CLI11::CLI11)
target_compile_definitions(flight_report PRIVATE
  FLIGHT_REPORT_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/report/plot_report.py"
  FLIGHT_REPORT_DEFAULT_SCENARIO="${PROJECT_SOURCE_DIR}/scenarios/turn.json")
flight_warnings(flight_report)
