# The DLSM package as a plugin for a LAMMPS you already have (LAMMPS's examples/plugins way:
# headers only, no LAMMPS build):
#
#   cmake -S cmake/plugin -B build-plugin -D LAMMPS_SOURCE_DIR=/path/to/lammps
#   cmake --build build-plugin -j 4
#   lmp -in in.x        with   plugin load /path/to/build-plugin/dlsmplugin.so   in the input
#
# LAMMPS_SOURCE_DIR is the top of the source tree (the one with src/ and examples/) of the same
# LAMMPS version as the host, which must be built with the PLUGIN package. The settings that
# change LAMMPS's class layout must match the host's: LAMMPS_SIZES (default smallbig) and
# BUILD_OMP (default on where the compiler has OpenMP, as in LAMMPS's own build); the plugin
# checks all three when it loads and stops with an error naming the option to change.
#
# Outputs: dlsmplugin.so (the loader: it checks the host, then loads the other two from beside
# itself), dlsmplugin_styles.so (all styles but the threaded ones) and dlsmplugin_omp.so
# (dlsm/omp, dlsm/damp/omp: loaded where the host has the OPENMP package); keep them together.

cmake_minimum_required(VERSION 3.16)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "build the plugin in a directory of its own (cmake -S cmake/plugin -B build-plugin)")
endif()
project(dlsmplugin LANGUAGES CXX)

set(LAMMPS_SOURCE_DIR "" CACHE PATH "Top of the source tree of the LAMMPS the plugin is for")
get_filename_component(_dlsm_default_sources "${CMAKE_CURRENT_LIST_DIR}/../../src/DLSM" ABSOLUTE)
set(DLSM_SOURCE_DIR "${_dlsm_default_sources}" CACHE PATH "The DLSM package sources")
if(NOT EXISTS "${LAMMPS_SOURCE_DIR}/src/lammps.h")
  message(FATAL_ERROR "LAMMPS_SOURCE_DIR must name the top of a LAMMPS source tree, the one with "
    "src/lammps.h (got '${LAMMPS_SOURCE_DIR}')")
endif()
set(_dlsm_interface "${LAMMPS_SOURCE_DIR}/examples/plugins/LAMMPSInterfaceCXX.cmake")
if(NOT EXISTS "${_dlsm_interface}")
  message(FATAL_ERROR "${_dlsm_interface} is missing: LAMMPS_SOURCE_DIR must be a complete LAMMPS "
    "source tree (with examples/plugins)")
endif()
if(NOT EXISTS "${DLSM_SOURCE_DIR}/pair_dlsm.cpp")
  message(FATAL_ERROR "DLSM_SOURCE_DIR must name the package sources, src/DLSM (got '${DLSM_SOURCE_DIR}')")
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

# LAMMPS's own description of its C++ interface for plugins: the interface target "lammps"
# (headers, MPI or its stubs, OpenMP, LAMMPS_SIZES)
set(LAMMPS_HEADER_DIR "${LAMMPS_SOURCE_DIR}/src")
include(CheckIncludeFileCXX)
include(${_dlsm_interface})
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

file(GLOB DLSM_SOURCES CONFIGURE_DEPENDS ${DLSM_SOURCE_DIR}/[^.]*.cpp)
set(DLSM_OMP_SOURCES ${DLSM_SOURCES})
list(FILTER DLSM_OMP_SOURCES INCLUDE REGEX "_omp\\.cpp$")
list(FILTER DLSM_SOURCES EXCLUDE REGEX "_omp\\.cpp$")

# compiled as in the package's own build (cmake/CMakeLists.txt): -O3 unrolls the bonds' short
# fixed-size loops, -fno-math-errno makes sqrt one instruction (the package never reads errno)
function(dlsm_plugin target)
  add_library(${target} MODULE ${ARGN})
  target_include_directories(${target} PRIVATE ${DLSM_SOURCE_DIR} ${LAMMPS_HEADER_DIR}/PLUGIN
    ${LAMMPS_HEADER_DIR}/OPENMP)
  target_compile_definitions(${target} PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
  target_link_libraries(${target} PRIVATE lammps Eigen3::Eigen)
  if(CMAKE_BUILD_TYPE MATCHES "Rel" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -O3 -fno-math-errno)
  endif()
  set_target_properties(${target} PROPERTIES PREFIX "" SUFFIX ".so")
  if(CMAKE_SYSTEM_NAME STREQUAL Darwin)
    set_target_properties(${target} PROPERTIES LINK_FLAGS "-Wl,-undefined,dynamic_lookup")
  endif()
endfunction()

dlsm_plugin(dlsmplugin ${CMAKE_CURRENT_LIST_DIR}/dlsmplugin.cpp)
dlsm_plugin(dlsmplugin_styles ${CMAKE_CURRENT_LIST_DIR}/dlsmplugin_styles.cpp ${DLSM_SOURCES})
dlsm_plugin(dlsmplugin_omp ${CMAKE_CURRENT_LIST_DIR}/dlsmplugin_omp.cpp ${DLSM_OMP_SOURCES})

message(STATUS "DLSM plugin for the LAMMPS in ${LAMMPS_SOURCE_DIR}: LAMMPS_SIZES ${LAMMPS_SIZES}, "
  "BUILD_MPI ${BUILD_MPI}, BUILD_OMP ${BUILD_OMP}")
