# Where no Kokkos is given, pick (and if need be build) the project's own Kokkos 3.4.01
# before project(), because a CUDA Kokkos 3.4 needs its nvcc_wrapper as the C++ compiler.
#
#   FLUIDIZE_KOKKOS_BACKEND = openmp (default) | serial | cuda
#   FLUIDIZE_KOKKOS_SOURCE  = a Kokkos release's source tarball (kokkos-4.6.01.tar.xz, ...) to
#                             build instead of Debian's 3.4.01
#   FLUIDIZE_CUDA_ARCH      = the GPU's compute capability without the dot (90 = H100/H200,
#                             80 = A100); default: the build machine's first GPU, else 90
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

# The architecture the bundled CUDA Kokkos, and so every kernel, is compiled for. Kernels of an
# older architecture run on a newer device through their PTX (compiled by the driver at load,
# slower); a newer one does not run at all.
if(FLUIDIZE_KOKKOS_BACKEND STREQUAL "cuda" AND NOT DEFINED CACHE{FLUIDIZE_CUDA_ARCH})
  set(_fluidize_arch 90)
  set(_fluidize_arch_from "no GPU on this machine: the default, H100/H200")
  find_program(_fluidize_nvidia_smi nvidia-smi)
  if(_fluidize_nvidia_smi)
    execute_process(COMMAND "${_fluidize_nvidia_smi}" --query-gpu=compute_cap --format=csv,noheader
                    OUTPUT_VARIABLE _smi OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _smi_rc ERROR_QUIET)
    string(REGEX MATCH "^([0-9]+)\\.([0-9])" _smi_cap "${_smi}")
    if(_smi_rc EQUAL 0 AND _smi_cap)
      set(_fluidize_arch "${CMAKE_MATCH_1}${CMAKE_MATCH_2}")
      set(_fluidize_arch_from "this machine's first GPU")
    endif()
  endif()
  set(FLUIDIZE_CUDA_ARCH "${_fluidize_arch}" CACHE STRING "CUDA compute capability to compile for (90 = H100)")
  message(STATUS "Fluidize: CUDA architecture sm_${FLUIDIZE_CUDA_ARCH} (${_fluidize_arch_from}; set FLUIDIZE_CUDA_ARCH to change)")
endif()
if(DEFINED CACHE{FLUIDIZE_CUDA_ARCH} AND NOT FLUIDIZE_CUDA_ARCH MATCHES "^[1-9][0-9]+$")
  message(FATAL_ERROR "FLUIDIZE_CUDA_ARCH='${FLUIDIZE_CUDA_ARCH}': expected a compute capability without the dot, e.g. 90 for H100, 80 for A100")
endif()

if(NOT _fluidize_user_kokkos)
  set(_fluidize_kokkos_build bash "${CMAKE_CURRENT_LIST_DIR}/../scripts/build-kokkos.sh" "${FLUIDIZE_KOKKOS_BACKEND}")
  if(FLUIDIZE_KOKKOS_SOURCE)
    set(_fluidize_kokkos_build bash "${CMAKE_CURRENT_LIST_DIR}/../scripts/build-kokkos-release.sh"
                               "${FLUIDIZE_KOKKOS_BACKEND}" "${FLUIDIZE_KOKKOS_SOURCE}")
  endif()
  if(FLUIDIZE_KOKKOS_BACKEND STREQUAL "cuda")
    list(APPEND _fluidize_kokkos_build "${FLUIDIZE_CUDA_ARCH}")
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
