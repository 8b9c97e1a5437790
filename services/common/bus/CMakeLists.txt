# flight_bus: the bus interface (include/bus/bus.hpp) with its three backends. Vendor
# headers appear only in fastdds/ and cyclone/.
set(FLIGHT_DDS_DIR ${PROJECT_SOURCE_DIR}/deploy/dds)
add_library(flight_bus STATIC
  src/bus.cpp
  src/inproc_bus.cpp
  src/lockstep.cpp
  src/trace.cpp
  fastdds/fastdds_bus.cpp
  cyclone/cyclone_bus.cpp)
target_include_directories(flight_bus PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(flight_bus PUBLIC flight_messages PRIVATE fastrtps fastcdr CycloneDDS::ddsc)
target_compile_definitions(flight_bus PRIVATE
  FLIGHT_DEFAULT_FASTDDS_PROFILES="${FLIGHT_DDS_DIR}/fastdds_profiles.xml"
  FLIGHT_DEFAULT_CYCLONE_CONFIG="${FLIGHT_DDS_DIR}/cyclonedds.xml")
flight_warnings(flight_bus)
