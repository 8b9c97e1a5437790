# fluid_rig: rig mode of the resolved CFD (issue 4 item 7).
add_library(fluid_rig_lib STATIC rig.cpp)
target_include_directories(fluid_rig_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fluid_rig_lib PUBLIC fluid_service)
flight_warnings(fluid_rig_lib)

add_executable(fluid_rig main.cpp)
target_link_libraries(fluid_rig PRIVATE fluid_rig_lib)
flight_warnings(fluid_rig)
