# recorder: the flight's observers and what they write (README.md beside this file). One job
# per library, each with its include folder; the programs include only those.
#   flight_analysis   analysis/   the paper's numbers from samples (circle fit, force balance), pure numerics
#   flight_log        flight_log/ a step's record, the status rule, history.csv, summary.json
#   flight_mcap       mcap/       the MCAP file format (no DDS)
#   flight_recording  recording/  the flight's topics as MCAP schemas and channels
#   flight_report_lib report/     the paper's figures and numbers from a recording (no DDS)
#   flight_monitor_lib, flight_recorder_lib, flight_replay_lib: the programs' DDS services
add_library(flight_analysis STATIC analysis/src/flight_summary.cpp analysis/src/turn_forces.cpp)
target_include_directories(flight_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/analysis/include)
target_link_libraries(flight_analysis PUBLIC Eigen3::Eigen)
flight_warnings(flight_analysis)

add_library(flight_log STATIC flight_log/src/flight_log.cpp flight_log/src/history.cpp)
target_include_directories(flight_log PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/flight_log/include)
target_link_libraries(flight_log PUBLIC flight_analysis flight_common flight_messages)
flight_warnings(flight_log)

find_package(ZLIB REQUIRED)
find_library(ZSTD_LIBRARY zstd REQUIRED)
find_path(ZSTD_INCLUDE_DIR zstd.h REQUIRED)
add_library(flight_mcap STATIC mcap/src/crc32.cpp mcap/src/writer.cpp mcap/src/reader.cpp)
target_include_directories(flight_mcap PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/mcap/include
                                       PRIVATE ${ZSTD_INCLUDE_DIR})
target_link_libraries(flight_mcap PRIVATE ${ZSTD_LIBRARY} ZLIB::ZLIB)
flight_warnings(flight_mcap)

add_library(flight_recording STATIC recording/src/flight_topics.cpp)
target_include_directories(flight_recording PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/recording/include)
target_link_libraries(flight_recording PUBLIC flight_mcap flight_bus)
flight_warnings(flight_recording)

# flight_monitor: history.csv, summary.json and progress, live.
add_library(flight_monitor_lib STATIC monitor/src/monitor.cpp)
target_include_directories(flight_monitor_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/monitor/include)
target_link_libraries(flight_monitor_lib PUBLIC flight_service flight_analysis PRIVATE flight_log)
flight_warnings(flight_monitor_lib)

add_executable(flight_monitor monitor/main.cpp)
target_link_libraries(flight_monitor PRIVATE flight_monitor_lib)
flight_warnings(flight_monitor)

# recorder: every topic into flight.mcap; `recorder recover` repairs a cut file.
add_library(flight_recorder_lib STATIC recorder/src/recorder.cpp)
target_include_directories(flight_recorder_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/recorder/include)
target_link_libraries(flight_recorder_lib PUBLIC flight_mcap flight_service PRIVATE flight_recording)
flight_warnings(flight_recorder_lib)

add_executable(recorder recorder/main.cpp)
target_link_libraries(recorder PRIVATE flight_recorder_lib)
flight_warnings(recorder)

# replay: a recording back onto DDS.
add_library(flight_replay_lib STATIC replay/src/replay.cpp)
target_include_directories(flight_replay_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/replay/include)
target_link_libraries(flight_replay_lib PUBLIC flight_mcap flight_bus PRIVATE flight_recording flight_service)
flight_warnings(flight_replay_lib)

add_executable(replay replay/main.cpp)
target_link_libraries(replay PRIVATE flight_replay_lib flight_service)
flight_warnings(replay)

# flight_report: the paper's figures and numbers from a recording.
add_library(flight_report_lib STATIC report/src/flight_report.cpp)
target_include_directories(flight_report_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/report/include)
target_link_libraries(flight_report_lib PUBLIC flight_log flight_analysis flight_messages PRIVATE flight_mcap)
flight_warnings(flight_report_lib)

add_executable(flight_report report/main.cpp)
target_link_libraries(flight_report PRIVATE flight_report_lib flight_common CLI11::CLI11)
target_compile_definitions(flight_report PRIVATE
  FLIGHT_REPORT_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/report/plot_report.py"
  FLIGHT_REPORT_DEFAULT_SCENARIO="${PROJECT_SOURCE_DIR}/scenarios/turn.json"
  FLIGHT_REPORT_DEFAULT_VEHICLE="${PROJECT_SOURCE_DIR}/vehicles/sd03.json"
  FLIGHT_REPORT_PAPER_TABLE="${CMAKE_CURRENT_SOURCE_DIR}/report/data/paper_table.json")
flight_warnings(flight_report)
