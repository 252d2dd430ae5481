# Where no Kokkos is given, pick (and if need be build) the project's own Kokkos 3.4.01
# before project(), because a CUDA Kokkos 3.4 needs its nvcc_wrapper as the C++ compiler.
#
#   FLUIDIZE_KOKKOS_BACKEND = openmp (default) | serial | cuda
#   FLUIDIZE_KOKKOS_SOURCE  = a Kokkos release's source tarball (kokkos-4.6.01.tar.xz, ...) to
#                             build instead of Debian's 3.4.01 (openmp or serial)
#
# A user's own Kokkos (Kokkos_DIR, Kokkos_ROOT or CMAKE_PREFIX_PATH) always wins; for a
# CUDA Kokkos of their own they set CMAKE_CXX_COMPILER themselves, as Kokkos documents.

set(FLUIDIZE_KOKKOS_BACKEND "openmp" CACHE STRING "Backend of the bundled Kokkos: openmp, serial or cuda")
set_property(CACHE FLUIDIZE_KOKKOS_BACKEND PROPERTY STRINGS openmp serial cuda)
if(NOT FLUIDIZE_KOKKOS_BACKEND MATCHES "^(openmp|serial|cuda)$")
  message(FATAL_ERROR "FLUIDIZE_KOKKOS_BACKEND='${FLUIDIZE_KOKKOS_BACKEND}': expected openmp, serial or cuda")
endif()

set(_fluidize_user_kokkos OFF)
if(Kokkos_DIR OR Kokkos_ROOT OR DEFINED ENV{Kokkos_ROOT} OR DEFINED ENV{Kokkos_DIR})
  set(_fluidize_user_kokkos ON)
endif()
# HPC modules usually put their Kokkos on CMAKE_PREFIX_PATH: use it when one is there.
set(_fluidize_prefixes ${CMAKE_PREFIX_PATH} $ENV{CMAKE_PREFIX_PATH})
string(REPLACE ":" ";" _fluidize_prefixes "${_fluidize_prefixes}")
foreach(_prefix IN LISTS _fluidize_prefixes)
  foreach(_lib lib lib64)
    if(EXISTS "${_prefix}/${_lib}/cmake/Kokkos/KokkosConfig.cmake")
      set(_fluidize_user_kokkos ON)
    endif()
  endforeach()
endforeach()

set(FLUIDIZE_KOKKOS_SOURCE "" CACHE FILEPATH "A Kokkos release's source tarball to build instead of Debian's 3.4.01")
if(NOT _fluidize_user_kokkos)
  set(_fluidize_kokkos_build bash "${CMAKE_CURRENT_LIST_DIR}/../scripts/build-kokkos.sh" "${FLUIDIZE_KOKKOS_BACKEND}")
  if(FLUIDIZE_KOKKOS_SOURCE)
    set(_fluidize_kokkos_build bash "${CMAKE_CURRENT_LIST_DIR}/../scripts/build-kokkos-release.sh"
                               "${FLUIDIZE_KOKKOS_BACKEND}" "${FLUIDIZE_KOKKOS_SOURCE}")
  endif()
  execute_process(
    COMMAND ${_fluidize_kokkos_build}
    OUTPUT_VARIABLE _fluidize_kokkos_prefix
    OUTPUT_STRIP_TRAILING_WHITESPACE
    RESULT_VARIABLE _fluidize_kokkos_rc)
  if(NOT _fluidize_kokkos_rc EQUAL 0)
    message(FATAL_ERROR "Building the bundled Kokkos (${FLUIDIZE_KOKKOS_BACKEND}) failed; see the log above")
  endif()
  set(Kokkos_DIR "${_fluidize_kokkos_prefix}/lib/cmake/Kokkos" CACHE PATH "Kokkos CMake package" FORCE)
  if(FLUIDIZE_KOKKOS_BACKEND STREQUAL "cuda" AND NOT CMAKE_CXX_COMPILER)
    set(CMAKE_CXX_COMPILER "${_fluidize_kokkos_prefix}/bin/nvcc_wrapper")
  endif()
endif()
