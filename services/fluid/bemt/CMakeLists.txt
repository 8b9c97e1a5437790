# fluid_bemt: the reduced-order `bemt` fidelity (DESIGN.md section 5) as a plain library:
# blade elements with momentum inflow, coaxial interference and quasi-steady fuselage drag.
# No DDS here; the fluid service wires it to topics. Every .cpp in src/ is picked up.
file(GLOB fluid_bemt_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(fluid_bemt STATIC ${fluid_bemt_sources})
target_include_directories(fluid_bemt PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fluid_bemt PUBLIC flight_common fluid_loads)
set_target_properties(fluid_bemt PROPERTIES POSITION_INDEPENDENT_CODE ON)
flight_warnings(fluid_bemt)
