# Everything generated from idl/flight.idl, at build time:
#   flight_messages   neutral C++ types + CDR codec (idl/generate_messages.py), used by services
#   flight_idl_fastdds  fastddsgen types (used only by the CDR conformance test)
#   flight_idl_cyclone  idlc C types and topic descriptors (used by the Cyclone conformance test
#                       and the external C autopilot)
set(FLIGHT_IDL_FILES ${CMAKE_CURRENT_SOURCE_DIR}/flight.idl)
set(gen ${CMAKE_CURRENT_BINARY_DIR}/generated)

add_custom_command(
  OUTPUT ${gen}/flight/messages.hpp
  COMMAND ${CMAKE_COMMAND} -E make_directory ${gen}/flight
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/generate_messages.py
          ${gen}/flight/messages.hpp ${FLIGHT_IDL_FILES}
  DEPENDS ${FLIGHT_IDL_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/generate_messages.py
  COMMENT "Generating neutral message types from flight.idl")
add_custom_target(flight_messages_gen DEPENDS ${gen}/flight/messages.hpp)
add_library(flight_messages INTERFACE)
add_dependencies(flight_messages flight_messages_gen)
target_include_directories(flight_messages INTERFACE ${gen}
                           ${PROJECT_SOURCE_DIR}/services/common/include)

# Fast DDS: fastddsgen (fastrtps 2.9 / fastddsgen 2.3).
find_program(FASTDDSGEN fastddsgen REQUIRED)
add_custom_command(
  OUTPUT ${gen}/fastdds/flight.cxx ${gen}/fastdds/flight.h
         ${gen}/fastdds/flightPubSubTypes.cxx ${gen}/fastdds/flightPubSubTypes.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${gen}/fastdds
  COMMAND ${FASTDDSGEN} -replace -d ${gen}/fastdds ${FLIGHT_IDL_FILES}
  DEPENDS ${FLIGHT_IDL_FILES}
  COMMENT "fastddsgen flight.idl")
add_library(flight_idl_fastdds STATIC ${gen}/fastdds/flight.cxx ${gen}/fastdds/flightPubSubTypes.cxx)
target_include_directories(flight_idl_fastdds PUBLIC ${gen}/fastdds)
target_link_libraries(flight_idl_fastdds PUBLIC fastrtps fastcdr)
set_target_properties(flight_idl_fastdds PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Cyclone DDS: idlc through Cyclone's own CMake function.
idlc_generate(TARGET flight_idl_cyclone FILES ${FLIGHT_IDL_FILES} WARNINGS no-implicit-extensibility)
