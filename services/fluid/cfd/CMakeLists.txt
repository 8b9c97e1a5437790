# fluid_cfd: the resolved Euler solver as a plain library (no DDS), DESIGN.md section 5.
# Mesh layer (mesh builder, Gmsh reader, checks, renumbering, VTU output) and numerics
# (physics, fluxes, gradients, limiter, residual, time stepping, boundaries) all live in src/;
# every .cpp there is picked up, so adding a file needs no edit here.
file(GLOB fluid_cfd_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(fluid_cfd STATIC ${fluid_cfd_sources})
target_include_directories(fluid_cfd PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${GMSH_INCLUDE_DIR})
# flight_common (no DDS) for the vehicle file of the vehicle geometry (vehicle_geometry.cpp).
target_link_libraries(fluid_cfd PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX ${GMSH_LIBRARY} flight_common)
set_target_properties(fluid_cfd PROPERTIES POSITION_INDEPENDENT_CODE ON)
flight_warnings(fluid_cfd)
