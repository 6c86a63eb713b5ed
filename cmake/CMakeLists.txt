# Build of LAMMPS with the DLSM package.
#
# Targets (all written to the top of the build directory):
#   lmp            LAMMPS with MPI, PLUGIN and the DLSM styles built in
#   dlsmplugin.so  the same styles as a plugin for any LAMMPS of the same version built with PLUGIN:
#                  a loader that checks the host and loads dlsmplugin_styles.so and, where the
#                  host has the OPENMP package, dlsmplugin_omp.so (the /omp styles);
#                  cmake/plugin builds the same three files against a LAMMPS source tree alone
#   lmp_plain      (LAMMPS's own target lmp) the same LAMMPS without the DLSM styles (host for the plugin test and for the
#                  peer benchmarks: it has the MOLECULE, PERI and BPM packages)
#
# Required variables:
#   LAMMPS_SOURCE_DIR  top of a LAMMPS source tree (the one with src/ and cmake/); cmake/setup.sh
#                      fetches and unpacks the pinned release when none is given
#   DLSM_SOURCE_DIR    the package sources (src/DLSM of this repository)
#   DLSM_PLUGIN_DIR    the plugin entry files (cmake/plugin of this repository)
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
set(DLSM_PLUGIN_DIR "${CMAKE_CURRENT_LIST_DIR}/plugin" CACHE PATH "The plugin entry files")
set(DLSM_TESTS_DIR "${CMAKE_CURRENT_LIST_DIR}/../tests/unit" CACHE PATH "Unit tests of the package")
foreach(_var LAMMPS_SOURCE_DIR DLSM_SOURCE_DIR DLSM_PLUGIN_DIR)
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
# position-independent objects, so that the same LAMMPS archive also makes liblammps.so (for
# LAMMPS's Python module, below) without compiling LAMMPS a second time
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()
add_subdirectory(${LAMMPS_SOURCE_DIR}/cmake lammps)

set(_lmp_defs $<TARGET_PROPERTY:lammps,COMPILE_DEFINITIONS>)
set(_lmp_incs $<TARGET_PROPERTY:lammps,INCLUDE_DIRECTORIES>)
set(LAMMPS_SRC ${LAMMPS_SOURCE_DIR}/src)
set(LAMMPS_STYLES ${CMAKE_BINARY_DIR}/lammps/styles)

file(GLOB DLSM_SOURCES CONFIGURE_DEPENDS ${DLSM_SOURCE_DIR}/[^.]*.cpp)
# the OPENMP variants (*_omp.cpp) build on LAMMPS's OPENMP package: in the plugin they go to the
# companion file, so that dlsmplugin.so loads into any LAMMPS of the same version built with
# OpenMP, with or without the OPENMP package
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

# LAMMPS as a shared library (the same objects as lmp_plain: no DLSM built in, the plugin
# loads into it), for LAMMPS's Python module: cmake/setup.sh puts it beside a copy of that
# module in build/python/lammps (examples/python)
file(WRITE ${CMAKE_BINARY_DIR}/lammps_shared.cpp "// liblammps.so: the whole LAMMPS archive\n")
add_library(lammps_shared SHARED ${CMAKE_BINARY_DIR}/lammps_shared.cpp)
target_link_libraries(lammps_shared PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,lammps>")
set_target_properties(lammps_shared PROPERTIES OUTPUT_NAME lammps)

# the plugin: its loader, the file of its styles and the file of the threaded ones
# (cmake/plugin/dlsmplugin.cpp says why three); the test fixtures: the loader claiming to be
# built for another LAMMPS version, without OpenMP, and with 64-bit IDs (each must refuse to
# load: tests/test_input_errors.py)
set_target_properties(dlsm_omp_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
function(dlsm_plugin target)
  add_library(${target} MODULE ${ARGN})
  target_include_directories(${target} PRIVATE ${DLSM_SOURCE_DIR} ${LAMMPS_SRC} ${LAMMPS_SRC}/PLUGIN
    ${LAMMPS_SRC}/OPENMP)
  target_compile_definitions(${target} PRIVATE ${_lmp_defs})
  target_link_libraries(${target} PRIVATE MPI::MPI_CXX OpenMP::OpenMP_CXX)
  set_target_properties(${target} PROPERTIES PREFIX "" SUFFIX ".so")
  add_dependencies(${target} lammps)
endfunction()
dlsm_plugin(dlsmplugin ${DLSM_PLUGIN_DIR}/dlsmplugin.cpp)
dlsm_plugin(dlsmplugin_styles ${DLSM_PLUGIN_DIR}/dlsmplugin_styles.cpp $<TARGET_OBJECTS:dlsm_objects>)
dlsm_plugin(dlsmplugin_omp ${DLSM_PLUGIN_DIR}/dlsmplugin_omp.cpp $<TARGET_OBJECTS:dlsm_omp_objects>)
dlsm_plugin(dlsmplugin_mismatch ${DLSM_PLUGIN_DIR}/dlsmplugin.cpp)
target_compile_definitions(dlsmplugin_mismatch PRIVATE "DLSM_PLUGIN_BUILT_FOR=\"1 Jan 2000\"")
dlsm_plugin(dlsmplugin_noomp ${DLSM_PLUGIN_DIR}/dlsmplugin.cpp)
target_compile_definitions(dlsmplugin_noomp PRIVATE DLSM_PLUGIN_OPENMP=0)
# (LAMMPS's definitions name its own sizes: this one gets only the other's)
add_library(dlsmplugin_bigbig MODULE ${DLSM_PLUGIN_DIR}/dlsmplugin.cpp)
target_include_directories(dlsmplugin_bigbig PRIVATE ${LAMMPS_SRC} ${LAMMPS_SRC}/PLUGIN)
target_compile_definitions(dlsmplugin_bigbig PRIVATE LAMMPS_BIGBIG)
target_link_libraries(dlsmplugin_bigbig PRIVATE MPI::MPI_CXX OpenMP::OpenMP_CXX)
set_target_properties(dlsmplugin_bigbig PROPERTIES PREFIX "" SUFFIX ".so")

# the plugin built with AddressSanitizer and UndefinedBehaviorSanitizer, for the fuzz test and
# tests/run_sanitized.sh: loaded into lmp_plain with the sanitizer runtimes preloaded
# (LD_PRELOAD), so only the package is instrumented and LAMMPS needs no second build
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(DLSM_SANITIZE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  # with its companion of the /omp styles (its host lmp_plain has the OPENMP package)
  function(dlsm_objects_asan target)
    add_library(${target} OBJECT ${ARGN})
    set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    target_include_directories(${target} PRIVATE ${DLSM_SOURCE_DIR} ${LAMMPS_SRC} ${LAMMPS_SRC}/PLUGIN
      ${LAMMPS_SRC}/OPENMP)
    target_compile_definitions(${target} PRIVATE ${_lmp_defs} OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
    target_compile_options(${target} PRIVATE ${DLSM_SANITIZE} -O1 -g)
    target_link_libraries(${target} PRIVATE Eigen3::Eigen MPI::MPI_CXX OpenMP::OpenMP_CXX)
    target_compile_features(${target} PRIVATE cxx_std_17)
    add_dependencies(${target} lammps)
  endfunction()
  dlsm_objects_asan(dlsm_objects_asan ${DLSM_SOURCES} ${DLSM_PLUGIN_DIR}/dlsmplugin_styles.cpp)
  dlsm_objects_asan(dlsm_omp_objects_asan ${DLSM_OMP_SOURCES} ${DLSM_PLUGIN_DIR}/dlsmplugin_omp.cpp)
  foreach(_kind _styles _omp)
    if(_kind STREQUAL "_styles")
      add_library(dlsmplugin_asan${_kind} MODULE $<TARGET_OBJECTS:dlsm_objects_asan>)
    else()
      add_library(dlsmplugin_asan${_kind} MODULE $<TARGET_OBJECTS:dlsm_omp_objects_asan>)
    endif()
    target_link_options(dlsmplugin_asan${_kind} PRIVATE ${DLSM_SANITIZE})
    target_link_libraries(dlsmplugin_asan${_kind} PRIVATE MPI::MPI_CXX OpenMP::OpenMP_CXX)
    set_target_properties(dlsmplugin_asan${_kind} PROPERTIES PREFIX "" SUFFIX ".so")
  endforeach()
  # its loader (the plugin's own: it holds no package code)
  dlsm_plugin(dlsmplugin_asan ${DLSM_PLUGIN_DIR}/dlsmplugin.cpp)
endif()

# the package must also compile with 64-bit atom IDs (-DLAMMPS_BIGBIG); objects only, so a
# default build checks it without a second LAMMPS build (cmake/setup.sh --bigbig builds one)
string(TOUPPER "${LAMMPS_SIZES}" _dlsm_sizes)
if(NOT _dlsm_sizes STREQUAL "BIGBIG")
  add_library(dlsm_bigbig_check OBJECT ${DLSM_SOURCES} ${DLSM_OMP_SOURCES} ${DLSM_PLUGIN_DIR}/dlsmplugin_styles.cpp)
  target_include_directories(dlsm_bigbig_check PRIVATE ${DLSM_SOURCE_DIR} ${LAMMPS_SRC} ${LAMMPS_SRC}/PLUGIN
    ${LAMMPS_SRC}/OPENMP)
  target_compile_definitions(dlsm_bigbig_check PRIVATE LAMMPS_BIGBIG OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
  target_link_libraries(dlsm_bigbig_check PRIVATE Eigen3::Eigen MPI::MPI_CXX OpenMP::OpenMP_CXX)
  target_compile_features(dlsm_bigbig_check PRIVATE cxx_std_17)
endif()

# unit tests of the pure physics functions (no LAMMPS), where GoogleTest is installed (only the
# tests need it)
find_package(GTest)
if(NOT GTest_FOUND)
  message(STATUS "GoogleTest not found: the unit tests (test_dlsm_physics) are not built")
endif()
if(EXISTS ${DLSM_TESTS_DIR}/test_dlsm_physics.cpp AND GTest_FOUND)
  add_executable(test_dlsm_physics ${DLSM_TESTS_DIR}/test_dlsm_physics.cpp)
  target_include_directories(test_dlsm_physics PRIVATE ${DLSM_SOURCE_DIR})
  target_link_libraries(test_dlsm_physics PRIVATE Eigen3::Eigen GTest::gtest_main)
  target_compile_features(test_dlsm_physics PRIVATE cxx_std_17)
endif()
