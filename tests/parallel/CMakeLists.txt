# The fluid over MPI ranks (issue 11), run under mpirun on 1 to 4 ranks (oversubscribed on a
# 2-core machine; one OpenMP thread a rank): the halo exchange, and the decomposed solver against
# the undecomposed one, on a rigid mesh and on the sliding suite's spinning rotor zones.
add_executable(parallel_tests mpi_main.cpp halo_exchange_test.cpp decomposed_solver_test.cpp)
target_link_libraries(parallel_tests PRIVATE fluid_cfd_parallel cfd_test_meshes GTest::gtest)
target_compile_definitions(parallel_tests PRIVATE CFD_SLIDING_TEST_DIR="${PROJECT_SOURCE_DIR}/tests/cfd_sliding")
flight_warnings(parallel_tests)
foreach(suite halo_exchange:HaloExchange decomposed_solver:DecomposedSolver)
  string(REPLACE ":" ";" suite ${suite})
  list(GET suite 0 name)
  list(GET suite 1 filter)
  foreach(ranks 1 2 3 4)
    add_test(NAME Parallel.${name}_on_${ranks}_ranks
             COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe --allow-run-as-root --mca btl self,vader
                     --mca btl_vader_single_copy_mechanism none ${MPIEXEC_NUMPROC_FLAG} ${ranks}
                     $<TARGET_FILE:parallel_tests> --gtest_filter=${filter}.*)
    set_tests_properties(Parallel.${name}_on_${ranks}_ranks PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1" TIMEOUT 170)
  endforeach()
endforeach()
# Hybrid: the decomposed solver with two OpenMP threads a rank (its loops over blocks, pieces
# and faces threaded as on one rank), still equal to the undecomposed solver bit for bit.
add_test(NAME Parallel.decomposed_solver_on_2_ranks_of_2_threads
         COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe --allow-run-as-root --mca btl self,vader
                 --mca btl_vader_single_copy_mechanism none ${MPIEXEC_NUMPROC_FLAG} 2
                 $<TARGET_FILE:parallel_tests> --gtest_filter=DecomposedSolver.*)
set_tests_properties(Parallel.decomposed_solver_on_2_ranks_of_2_threads PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2"
                     TIMEOUT 170)
