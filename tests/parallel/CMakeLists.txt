# The fluid over MPI ranks (issue 11), run under mpirun on 1 to 4 ranks (oversubscribed on a
# 2-core machine; one OpenMP thread a rank).
add_executable(parallel_tests halo_exchange_test.cpp)
target_link_libraries(parallel_tests PRIVATE fluid_cfd_parallel cfd_test_meshes GTest::gtest)
flight_warnings(parallel_tests)
foreach(ranks 1 2 3 4)
  add_test(NAME Parallel.halo_exchange_on_${ranks}_ranks
           COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe --allow-run-as-root --mca btl self,vader
                   --mca btl_vader_single_copy_mechanism none ${MPIEXEC_NUMPROC_FLAG} ${ranks}
                   $<TARGET_FILE:parallel_tests>)
  set_tests_properties(Parallel.halo_exchange_on_${ranks}_ranks PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1" TIMEOUT 120)
endforeach()
