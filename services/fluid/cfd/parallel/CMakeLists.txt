# fluid_cfd_parallel: the fluid over MPI ranks (issue 11): the halo exchange of a decomposed
# mesh (cfd/partition.hpp makes the parts) and the solver over ranks (cfd/decomposed_solver.hpp,
# the MPI side of the solver's RankCoupling). Open MPI from Debian (libopenmpi-dev).
fluid_room(fluid_cfd_parallel)
target_link_libraries(fluid_cfd_parallel PUBLIC fluid_cfd_mesh fluid_cfd_solver MPI::MPI_CXX)
