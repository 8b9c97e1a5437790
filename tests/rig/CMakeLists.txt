add_test(NAME Rig.held_rotor_obeys_similarity_and_gives_positive_K_T_and_K_A COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/rig_test.sh)
set_tests_properties(Rig.held_rotor_obeys_similarity_and_gives_positive_K_T_and_K_A PROPERTIES
  ENVIRONMENT "FLIGHT_BUILD_DIR=${PROJECT_BINARY_DIR}" TIMEOUT 300)
