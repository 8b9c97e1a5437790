# flight_mesh: meshes a vehicle file into one MSH 4.1 file per zone (cfd/vehicle_geometry.hpp).
add_executable(flight_mesh flight_mesh.cpp)
target_link_libraries(flight_mesh PRIVATE fluid_cfd flight_common CLI11::CLI11)
flight_warnings(flight_mesh)
