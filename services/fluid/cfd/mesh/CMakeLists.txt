# fluid_cfd_mesh: from elements (a Gmsh file, a generator) to the face-based cfd::Mesh; one
# Gmsh session type; multi-zone joining; METIS partitions; VTU output of a mesh and its fields.
fluid_room(fluid_cfd_mesh)
target_include_directories(fluid_cfd_mesh PUBLIC ${GMSH_INCLUDE_DIR})
target_include_directories(fluid_cfd_mesh PRIVATE ${METIS_INCLUDE_DIR})
# flight_common for flight::sync_file / write_file_atomically (files that survive full disks).
target_link_libraries(fluid_cfd_mesh PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX ${GMSH_LIBRARY} ${METIS_LIBRARY} flight_common)
