# The example external autopilot: C on Cyclone DDS's C API, built only from idl/ with idlc
# (flight_idl_cyclone, generated in idl/CMakeLists.txt).
add_executable(external_autopilot external_autopilot.c)
target_link_libraries(external_autopilot PRIVATE flight_idl_cyclone CycloneDDS::ddsc m)
set_target_properties(external_autopilot PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON)
target_compile_options(external_autopilot PRIVATE -Wall -Wextra -Wpedantic)
