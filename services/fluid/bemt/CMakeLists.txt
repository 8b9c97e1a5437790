# fluid_bemt: the reduced-order `bemt` fidelity (DESIGN.md section 5) as a plain library:
# blade elements with momentum inflow, coaxial interference and quasi-steady fuselage drag.
# No DDS here; the fluid service wires it to topics. Every .cpp in src/ is picked up.
file(GLOB fluid_bemt_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(fluid_bemt STATIC ${fluid_bemt_sources})
target_include_directories(fluid_bemt PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fluid_bemt PUBLIC flight_common fluid_loads)
set_target_properties(fluid_bemt PROPERTIES POSITION_INDEPENDENT_CODE ON)
flight_warnings(fluid_bemt)
# bemt_plant: the bemt model's rotor plant as a file (flight/rotor_plant.hpp), written at set-up
# so that the autopilot reads it and links no fidelity. Built where deploy/flight.sh looks.
add_executable(bemt_plant plant_tool/bemt_plant.cpp)
target_link_libraries(bemt_plant PRIVATE fluid_bemt flight_common CLI11::CLI11)
set_target_properties(bemt_plant PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/services/fluid/bemt)
flight_warnings(bemt_plant)
