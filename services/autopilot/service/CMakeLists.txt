add_library(autopilot_service STATIC autopilot_service.cpp)
target_include_directories(autopilot_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# No fluid fidelity here, nor in the program: the gain design reads the rotor plant from the
# --rotor-plant file (the rig's or bemt_plant's, flight/rotor_plant.hpp).
target_link_libraries(autopilot_service PUBLIC flight_service autopilot_core flight_common)
flight_warnings(autopilot_service)

add_executable(autopilot main.cpp)
target_link_libraries(autopilot PRIVATE autopilot_service)
flight_warnings(autopilot)
