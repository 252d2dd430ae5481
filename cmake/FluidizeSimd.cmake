# FLUIDIZE_SIMD: the width of the SIMD lanes in which the host kernels treat contacts and
# particles side by side (core/lanes.hpp). Results do not depend on it: a lane computes the
# scalar code's bits.
#   auto (default): AVX2, four lanes, where the compiler takes -mavx2 and the machine that
#                   configures runs it; otherwise SSE2, two lanes (every x86-64)
#   avx2:           always (the binaries then need an AVX2 CPU, e.g. when cross-building)
#   sse2:           two lanes, for binaries that must run on any x86-64
# Device builds (CUDA) compile no lanes.
set(FLUIDIZE_SIMD auto CACHE STRING "Host SIMD lanes of the DEM kernels: auto, avx2 or sse2")
set_property(CACHE FLUIDIZE_SIMD PROPERTY STRINGS auto avx2 sse2)
if(NOT FLUIDIZE_SIMD MATCHES "^(auto|avx2|sse2)$")
  message(FATAL_ERROR "FLUIDIZE_SIMD must be auto, avx2 or sse2, not '${FLUIDIZE_SIMD}'")
endif()

set(_fluidize_avx2 OFF)
if(NOT FLUIDIZE_CUDA AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  if(FLUIDIZE_SIMD STREQUAL "avx2")
    set(_fluidize_avx2 ON)
  elseif(FLUIDIZE_SIMD STREQUAL "auto")
    include(CheckCXXSourceRuns)
    set(CMAKE_REQUIRED_FLAGS -mavx2)
    check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx2\") ? 0 : 1; }" FLUIDIZE_MACHINE_RUNS_AVX2)
    unset(CMAKE_REQUIRED_FLAGS)
    set(_fluidize_avx2 ${FLUIDIZE_MACHINE_RUNS_AVX2})
  endif()
endif()
if(_fluidize_avx2)
  target_compile_options(fluidize_options INTERFACE -mavx2)
  message(STATUS "Fluidize host SIMD lanes: AVX2 (4 x double)")
elseif(FLUIDIZE_CUDA)
  message(STATUS "Fluidize host SIMD lanes: none (CUDA build)")
else()
  message(STATUS "Fluidize host SIMD lanes: SSE2 (2 x double) where the target is x86-64")
endif()
