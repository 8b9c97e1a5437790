# Every subfolder with a CMakeLists.txt is one area's suite. FLIGHT_SKIP_AREAS (a CMake
# list) leaves areas out, for building one part while another is being rewritten.
set(FLIGHT_SKIP_AREAS "" CACHE STRING "test and bench areas to leave out")
file(GLOB areas LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(area ${areas})
  get_filename_component(area_name ${area} NAME)
  if(IS_DIRECTORY ${area} AND EXISTS ${area}/CMakeLists.txt AND NOT area_name IN_LIST FLIGHT_SKIP_AREAS)
    add_subdirectory(${area})
  endif()
endforeach()
