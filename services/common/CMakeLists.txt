# flight_common: configuration, vehicle, scenario and frames, shared by every service.
# It knows nothing of DDS (the bus lives in services/common/bus and its backends).
file(GLOB common_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(flight_common STATIC ${common_sources})
target_include_directories(flight_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(flight_common PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
flight_warnings(flight_common)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bus/CMakeLists.txt)
  add_subdirectory(bus)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/service/CMakeLists.txt)
  add_subdirectory(service)
endif()
