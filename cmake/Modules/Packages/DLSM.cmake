# DLSM package in LAMMPS's own CMake build (-D PKG_DLSM=on): this file goes to
# cmake/Modules/Packages/DLSM.cmake of the LAMMPS tree, and the package sources to src/DLSM
# (cmake/check_in_lammps.sh does both on a copy of the pinned tree and builds it).
#
# - Eigen 3 (headers only) is required, found as CMake's Eigen3 package.
# - The threaded variants (*_omp.cpp: pair_style dlsm/omp, fix dlsm/damp/omp) build on the
#   OPENMP package: without it they and their styles are left out (as PHONON.cmake does).
# - The package's sources are compiled with -O3 -fno-math-errno in optimised builds, as in the
#   package's own build: the bonds' short fixed-size loops are unrolled and vectorised, and sqrt
#   is one instruction (the package never reads errno).

find_package(Eigen3 3.3 NO_MODULE)
if(NOT Eigen3_FOUND)
  message(FATAL_ERROR "The DLSM package needs Eigen 3.3 or later (Debian: libeigen3-dev); "
    "point CMake to it with -D Eigen3_DIR=<dir of Eigen3Config.cmake>")
endif()
target_link_libraries(lammps PRIVATE Eigen3::Eigen)

file(GLOB DLSM_OMP_SOURCES ${DLSM_SOURCES_DIR}/[^.]*_omp.cpp)
if(NOT PKG_OPENMP)
  get_target_property(_dlsm_lammps_sources lammps SOURCES)
  list(REMOVE_ITEM _dlsm_lammps_sources ${DLSM_OMP_SOURCES})
  set_property(TARGET lammps PROPERTY SOURCES "${_dlsm_lammps_sources}")
  foreach(_kind PAIR FIX)
    get_property(_dlsm_headers GLOBAL PROPERTY ${_kind})
    list(FILTER _dlsm_headers EXCLUDE REGEX "${DLSM_SOURCES_DIR}/[^/]*_omp\\.h$")
    set_property(GLOBAL PROPERTY ${_kind} "${_dlsm_headers}")
  endforeach()
endif()

if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  file(GLOB _dlsm_sources ${DLSM_SOURCES_DIR}/[^.]*.cpp)
  set_source_files_properties(${_dlsm_sources} PROPERTIES
    COMPILE_OPTIONS "$<$<CONFIG:Release,RelWithDebInfo>:-O3;-fno-math-errno>")
endif()
