# fluid: the fidelities (cfd/ = resolved Euler solver, bemt/ = reduced order) and the service.
add_library(fluid_loads INTERFACE)
target_include_directories(fluid_loads INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fluid_loads INTERFACE Eigen3::Eigen)

foreach(part cfd bemt service mesh_tool rig)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
