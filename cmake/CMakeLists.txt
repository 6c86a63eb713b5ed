# Build of LAMMPS with the DLSM package.
#
# Targets (all written to the top of the build directory):
#   lmp            LAMMPS with MPI, PLUGIN and the DLSM styles built in
#   dlsmplugin.so  the same styles as a plugin for any LAMMPS of the same version built with PLUGIN
#   lmp_plain      (LAMMPS's own target lmp) the same LAMMPS without the DLSM styles (host for the plugin test and for the
#                  peer benchmarks: it has the MOLECULE, PERI and BPM packages)
#
# Required variables:
#   LAMMPS_SOURCE_DIR  top of a LAMMPS source tree (the one with src/ and cmake/); cmake/setup.sh
#                      fetches and unpacks the pinned release when none is given
#   DLSM_SOURCE_DIR    the package sources (src/DLSM of this repository)
#
# The styles are built in without patching the LAMMPS tree: LAMMPS is added as a sub-project
# (giving liblammps_plain.a and lmp_plain), and lmp recompiles only the LAMMPS files that
# include the generated style headers of the kinds DLSM adds (DLSM_STYLE_USERS below) against
# style headers that also list the DLSM styles. Their objects take precedence over the
# archive members.

cmake_minimum_required(VERSION 3.16)
project(dlsm CXX C)

set(LAMMPS_SOURCE_DIR "" CACHE PATH "Top of the LAMMPS source tree")
set(DLSM_SOURCE_DIR "${CMAKE_CURRENT_LIST_DIR}/../src/DLSM" CACHE PATH "The DLSM package sources")
set(DLSM_TESTS_DIR "${CMAKE_CURRENT_LIST_DIR}/../tests/unit" CACHE PATH "Unit tests of the package")
foreach(_var LAMMPS_SOURCE_DIR DLSM_SOURCE_DIR)
  if(NOT IS_DIRECTORY "${${_var}}")
    message(FATAL_ERROR "${_var} must name a directory (got '${${_var}}')")
  endif()
endforeach()
if(NOT EXISTS "${LAMMPS_SOURCE_DIR}/cmake/CMakeLists.txt")
  message(FATAL_ERROR "LAMMPS_SOURCE_DIR=${LAMMPS_SOURCE_DIR} is not a LAMMPS source tree")
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(MPI REQUIRED COMPONENTS CXX)

# LAMMPS configuration: MPI, plugins, and the peer packages for the benchmarks
set(BUILD_MPI ON CACHE BOOL "" FORCE)
# OpenMP threads and LAMMPS's OPENMP package: the host of pair_style dlsm/omp (-sf omp)
set(BUILD_OMP ON CACHE BOOL "" FORCE)
set(PKG_OPENMP ON CACHE BOOL "" FORCE)
set(PKG_PLUGIN ON CACHE BOOL "" FORCE)
set(PKG_MOLECULE ON CACHE BOOL "")
set(PKG_PERI ON CACHE BOOL "")
set(PKG_BPM ON CACHE BOOL "")
set(LAMMPS_MACHINE plain CACHE STRING "" FORCE)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()
add_subdirectory(${LAMMPS_SOURCE_DIR}/cmake lammps)

set(_lmp_defs $<TARGET_PROPERTY:lammps,COMPILE_DEFINITIONS>)
set(_lmp_incs $<TARGET_PROPERTY:lammps,INCLUDE_DIRECTORIES>)
set(LAMMPS_SRC ${LAMMPS_SOURCE_DIR}/src)
set(LAMMPS_STYLES ${CMAKE_BINARY_DIR}/lammps/styles)

file(GLOB DLSM_SOURCES CONFIGURE_DEPENDS ${DLSM_SOURCE_DIR}/[^.]*.cpp)
list(FILTER DLSM_SOURCES EXCLUDE REGEX "dlsmplugin\\.cpp$")
# the OPENMP variants (*_omp.cpp) build on LAMMPS's OPENMP package: built into lmp only, so the
# plugin loads into any LAMMPS of the same version built with OpenMP, with or without the
# OPENMP package
set(DLSM_OMP_SOURCES ${DLSM_SOURCES})
list(FILTER DLSM_OMP_SOURCES INCLUDE REGEX "_omp\\.cpp$")
list(FILTER DLSM_SOURCES EXCLUDE REGEX "_omp\\.cpp$")
# LAMMPS's headers depend on -fopenmp (MyPage pads itself for threads): every object that
# includes them is compiled with the same OpenMP flags as LAMMPS
find_package(OpenMP REQUIRED COMPONENTS CXX)

# style headers = LAMMPS's plus the DLSM styles
set(DLSM_STYLES ${CMAKE_BINARY_DIR}/dlsm_styles)
RegisterStyles(${DLSM_SOURCE_DIR})
GenerateStyleHeaders(${DLSM_STYLES})
file(READ ${LAMMPS_STYLES}/lmpinstalledpkgs.h _pkgs)
string(REPLACE "  NULL\n" "  \"DLSM\",\n  NULL\n" _pkgs "${_pkgs}")
file(WRITE ${DLSM_STYLES}/lmpinstalledpkgs.h.tmp "${_pkgs}")
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different ${DLSM_STYLES}/lmpinstalledpkgs.h.tmp
  ${DLSM_STYLES}/lmpinstalledpkgs.h)

# an object library of package sources, compiled as the released package is: LAMMPS's
# definitions, its OpenMP flags, and -O3 (the bond loops are short fixed-size loops: -O3
# unrolls and vectorises them, GCC 12; -fno-math-errno lets sqrt be one instruction, the
# package never reads errno)
function(dlsm_objects_of target)
  add_library(${target} OBJECT ${ARGN})
  target_include_directories(${target} PRIVATE ${DLSM_SOURCE_DIR} ${LAMMPS_SRC})
  target_compile_definitions(${target} PRIVATE ${_lmp_defs} OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
  target_link_libraries(${target} PRIVATE Eigen3::Eigen MPI::MPI_CXX OpenMP::OpenMP_CXX)
  if(CMAKE_BUILD_TYPE MATCHES "Rel" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -O3 -fno-math-errno)
  endif()
  target_compile_features(${target} PRIVATE cxx_std_17)
  add_dependencies(${target} lammps)
endfunction()

# the package, shared by lmp and the plugin; its OPENMP variants, for lmp
dlsm_objects_of(dlsm_objects ${DLSM_SOURCES})
set_target_properties(dlsm_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
dlsm_objects_of(dlsm_omp_objects ${DLSM_OMP_SOURCES})
target_include_directories(dlsm_omp_objects PRIVATE ${LAMMPS_SRC}/OPENMP)

# the LAMMPS files that include the style headers of the kinds DLSM adds (pair: force.cpp,
# fix and compute: modify.cpp, command: input.cpp, the style lists: lammps.cpp)
set(DLSM_STYLE_USERS force.cpp modify.cpp input.cpp lammps.cpp)
list(TRANSFORM DLSM_STYLE_USERS PREPEND ${LAMMPS_SRC}/)
add_executable(lmp_dlsm ${LAMMPS_SRC}/main.cpp ${DLSM_STYLE_USERS} $<TARGET_OBJECTS:dlsm_objects>
  $<TARGET_OBJECTS:dlsm_omp_objects>)
target_include_directories(lmp_dlsm BEFORE PRIVATE ${DLSM_STYLES} ${DLSM_SOURCE_DIR})
target_include_directories(lmp_dlsm PRIVATE ${_lmp_incs})
target_compile_definitions(lmp_dlsm PRIVATE ${_lmp_defs})
target_link_libraries(lmp_dlsm PRIVATE lammps OpenMP::OpenMP_CXX)
set_target_properties(lmp_dlsm PROPERTIES OUTPUT_NAME lmp ENABLE_EXPORTS TRUE)

add_library(dlsmplugin MODULE ${DLSM_SOURCE_DIR}/dlsmplugin.cpp $<TARGET_OBJECTS:dlsm_objects>)
target_include_directories(dlsmplugin PRIVATE ${DLSM_SOURCE_DIR} ${LAMMPS_SRC} ${LAMMPS_STYLES})
target_compile_definitions(dlsmplugin PRIVATE ${_lmp_defs})
target_link_libraries(dlsmplugin PRIVATE MPI::MPI_CXX OpenMP::OpenMP_CXX)
set_target_properties(dlsmplugin PROPERTIES PREFIX "" SUFFIX ".so")
add_dependencies(dlsmplugin lammps)

# test fixture: the same plugin, claiming to be built for another LAMMPS version (it must refuse
# to load: tests/test_input_errors.py)
add_library(dlsmplugin_mismatch MODULE ${DLSM_SOURCE_DIR}/dlsmplugin.cpp $<TARGET_OBJECTS:dlsm_objects>)
target_include_directories(dlsmplugin_mismatch PRIVATE ${DLSM_SOURCE_DIR} ${LAMMPS_SRC} ${LAMMPS_STYLES})
target_compile_definitions(dlsmplugin_mismatch PRIVATE ${_lmp_defs} "DLSM_PLUGIN_BUILT_FOR=\"1 Jan 2000\"")
target_link_libraries(dlsmplugin_mismatch PRIVATE MPI::MPI_CXX OpenMP::OpenMP_CXX)
set_target_properties(dlsmplugin_mismatch PROPERTIES PREFIX "" SUFFIX ".so")
add_dependencies(dlsmplugin_mismatch lammps)

# the plugin built with AddressSanitizer and UndefinedBehaviorSanitizer, for the fuzz test and
# tests/run_sanitized.sh: loaded into lmp_plain with the sanitizer runtimes preloaded
# (LD_PRELOAD), so only the package is instrumented and LAMMPS needs no second build
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(DLSM_SANITIZE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  # (with pair_style dlsm/omp: its host lmp_plain has the OPENMP package)
  add_library(dlsm_objects_asan OBJECT ${DLSM_SOURCES} ${DLSM_OMP_SOURCES} ${DLSM_SOURCE_DIR}/dlsmplugin.cpp)
  set_target_properties(dlsm_objects_asan PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(dlsm_objects_asan PRIVATE ${DLSM_SOURCE_DIR} ${LAMMPS_SRC} ${LAMMPS_STYLES}
    ${LAMMPS_SRC}/OPENMP)
  target_compile_definitions(dlsm_objects_asan PRIVATE ${_lmp_defs} OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX
    DLSM_PLUGIN_OMP)
  target_compile_options(dlsm_objects_asan PRIVATE ${DLSM_SANITIZE} -O1 -g)
  target_link_libraries(dlsm_objects_asan PRIVATE Eigen3::Eigen MPI::MPI_CXX OpenMP::OpenMP_CXX)
  target_compile_features(dlsm_objects_asan PRIVATE cxx_std_17)
  add_dependencies(dlsm_objects_asan lammps)
  add_library(dlsmplugin_asan MODULE $<TARGET_OBJECTS:dlsm_objects_asan>)
  target_link_options(dlsmplugin_asan PRIVATE ${DLSM_SANITIZE})
  target_link_libraries(dlsmplugin_asan PRIVATE MPI::MPI_CXX OpenMP::OpenMP_CXX)
  set_target_properties(dlsmplugin_asan PROPERTIES PREFIX "" SUFFIX ".so")
endif()

# the package must also compile with 64-bit atom IDs (-DLAMMPS_BIGBIG); objects only, so a
# default build checks it without a second LAMMPS build (cmake/setup.sh --bigbig builds one)
string(TOUPPER "${LAMMPS_SIZES}" _dlsm_sizes)
if(NOT _dlsm_sizes STREQUAL "BIGBIG")
  add_library(dlsm_bigbig_check OBJECT ${DLSM_SOURCES} ${DLSM_OMP_SOURCES} ${DLSM_SOURCE_DIR}/dlsmplugin.cpp)
  target_include_directories(dlsm_bigbig_check PRIVATE ${DLSM_SOURCE_DIR} ${LAMMPS_SRC} ${LAMMPS_STYLES}
    ${LAMMPS_SRC}/OPENMP)
  target_compile_definitions(dlsm_bigbig_check PRIVATE LAMMPS_BIGBIG OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
  target_link_libraries(dlsm_bigbig_check PRIVATE Eigen3::Eigen MPI::MPI_CXX OpenMP::OpenMP_CXX)
  target_compile_features(dlsm_bigbig_check PRIVATE cxx_std_17)
endif()

# unit tests of the pure physics functions (no LAMMPS)
if(EXISTS ${DLSM_TESTS_DIR}/test_dlsm_physics.cpp)
  add_executable(test_dlsm_physics ${DLSM_TESTS_DIR}/test_dlsm_physics.cpp)
  target_include_directories(test_dlsm_physics PRIVATE ${DLSM_SOURCE_DIR})
  find_package(GTest REQUIRED)
  target_link_libraries(test_dlsm_physics PRIVATE Eigen3::Eigen GTest::gtest_main)
  target_compile_features(test_dlsm_physics PRIVATE cxx_std_17)
endif()
