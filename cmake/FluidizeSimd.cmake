# FLUIDIZE_SIMD: the width of the SIMD lanes in which the host kernels treat contacts and
# particles side by side (core/lanes.hpp). Results do not depend on it: a lane computes the
# scalar code's bits.
#   auto (default): the widest of AVX-512 (eight lanes) and AVX2 (four) that the machine which
#                   configures runs; otherwise SSE2, two lanes (every x86-64)
#   avx512:         always eight lanes (the binaries then need an AVX-512F CPU)
#   avx2:           always four (the binaries then need an AVX2 CPU, e.g. when cross-building)
#   sse2:           two lanes, for binaries that must run on any x86-64
# Device builds (CUDA) compile no lanes.
set(FLUIDIZE_SIMD auto CACHE STRING "Host SIMD lanes of the DEM kernels: auto, avx512, avx2 or sse2")
set_property(CACHE FLUIDIZE_SIMD PROPERTY STRINGS auto avx512 avx2 sse2)
if(NOT FLUIDIZE_SIMD MATCHES "^(auto|avx512|avx2|sse2)$")
  message(FATAL_ERROR "FLUIDIZE_SIMD must be auto, avx512, avx2 or sse2, not '${FLUIDIZE_SIMD}'")
endif()

set(_fluidize_simd sse2)
if(NOT FLUIDIZE_CUDA AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  if(FLUIDIZE_SIMD MATCHES "^(avx512|avx2)$")
    set(_fluidize_simd ${FLUIDIZE_SIMD})
  elseif(FLUIDIZE_SIMD STREQUAL "auto")
    include(CheckCXXSourceRuns)
    set(CMAKE_REQUIRED_FLAGS -mavx512f)
    check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx512f\") ? 0 : 1; }" FLUIDIZE_MACHINE_RUNS_AVX512)
    set(CMAKE_REQUIRED_FLAGS -mavx2)
    check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx2\") ? 0 : 1; }" FLUIDIZE_MACHINE_RUNS_AVX2)
    unset(CMAKE_REQUIRED_FLAGS)
    if(FLUIDIZE_MACHINE_RUNS_AVX512)
      set(_fluidize_simd avx512)
    elseif(FLUIDIZE_MACHINE_RUNS_AVX2)
      set(_fluidize_simd avx2)
    endif()
  endif()
endif()
if(_fluidize_simd STREQUAL "avx512")
  target_compile_options(fluidize_options INTERFACE -mavx512f)
  message(STATUS "Fluidize host SIMD lanes: AVX-512 (8 x double)")
elseif(_fluidize_simd STREQUAL "avx2")
  target_compile_options(fluidize_options INTERFACE -mavx2)
  message(STATUS "Fluidize host SIMD lanes: AVX2 (4 x double)")
elseif(FLUIDIZE_CUDA)
  message(STATUS "Fluidize host SIMD lanes: none (CUDA build)")
else()
  message(STATUS "Fluidize host SIMD lanes: SSE2 (2 x double) where the target is x86-64")
endif()
# Eigen's AVX-512 path demands FMA, and its vector paths differ in rounding from its scalar one;
# its only users here are 3x3 analyses (the orientation order parameter) and test oracles, so
# Eigen runs scalar in every build and those figures do not depend on FLUIDIZE_SIMD either.
target_compile_definitions(fluidize_options INTERFACE EIGEN_DONT_VECTORIZE)
