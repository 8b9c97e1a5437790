# Every subfolder with a CMakeLists.txt is one area's suite.
file(GLOB areas LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(area ${areas})
  if(IS_DIRECTORY ${area} AND EXISTS ${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
