cmake_minimum_required(VERSION 3.25)
project(digital_flight VERSION 0.1 LANGUAGES C CXX)

# Digital Flight: an eVTOL octorotor flown by CFD loads, as DDS services.
# Every dependency is a Debian package; deploy/setup.sh installs them.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(CycloneDDS REQUIRED)
find_package(GTest REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)
find_library(GMSH_LIBRARY gmsh REQUIRED)
# METIS 5 (Debian libmetis-dev) partitions the fluid's cells for MPI (cfd/partition.hpp).
find_path(METIS_INCLUDE_DIR metis.h REQUIRED)
find_library(METIS_LIBRARY metis REQUIRED)
# MPI (Debian's Open MPI) for the fluid over many ranks (services/fluid/cfd/parallel).
find_package(MPI REQUIRED COMPONENTS CXX)

# Warnings for our own code (generated code is compiled without them).
function(flight_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
endfunction()

# tests/ and bench/: every subfolder of the calling folder with a CMakeLists.txt is one area's
# suite. FLIGHT_SKIP_AREAS (a CMake list) leaves areas out, for building one part while another
# is being rewritten.
set(FLIGHT_SKIP_AREAS "" CACHE STRING "test and bench areas to leave out")
macro(flight_add_areas)
  file(GLOB areas LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
  foreach(area ${areas})
    get_filename_component(area_name ${area} NAME)
    if(IS_DIRECTORY ${area} AND EXISTS ${area}/CMakeLists.txt AND NOT area_name IN_LIST FLIGHT_SKIP_AREAS)
      add_subdirectory(${area})
    endif()
  endforeach()
endmacro()

enable_testing()
include(GoogleTest)

add_subdirectory(idl)
add_subdirectory(services/common)
add_subdirectory(services/dynamics)
add_subdirectory(services/autopilot)
add_subdirectory(services/fluid)
add_subdirectory(services/recorder)
add_subdirectory(tests)
add_subdirectory(bench)

# libFuzzer harnesses (deploy/fuzz.sh): clang only, in their own build; gcc builds never see fuzz/.
option(FLIGHT_FUZZ "build the libFuzzer harnesses of fuzz/ (clang++)" OFF)
if(FLIGHT_FUZZ)
  add_subdirectory(fuzz)
endif()
