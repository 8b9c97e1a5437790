# The resolved Euler solver as plain libraries (no DDS, no vehicle file), DESIGN.md section 5:
#   mesh/     fluid_cfd_mesh     elements, the face-based mesh, checks, renumbering, Gmsh, VTU
#   sliding/  fluid_cfd_sliding  rotating zones and their non-conforming interfaces
#   solver/   fluid_cfd_solver   physics, Roe flux, gradients, limiters, residual, dual time
#   parallel/ fluid_cfd_parallel the halo exchange over MPI ranks (issue 11; Open MPI)
# fluid_cfd is the first three, for the suites that test the solver whole.
foreach(room mesh sliding solver parallel)
  add_subdirectory(${room})
endforeach()
add_library(fluid_cfd INTERFACE)
target_link_libraries(fluid_cfd INTERFACE fluid_cfd_mesh fluid_cfd_sliding fluid_cfd_solver)
