cmake_minimum_required(VERSION 3.16)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
# Must run before project(): a CUDA build compiles everything with Kokkos' nvcc_wrapper.
include(FluidizeKokkosCompiler)

project(Fluidize VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FLUIDIZE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FLUIDIZE_WERROR "Treat warnings in Fluidize code as errors" ON)
option(FLUIDIZE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

include(FluidizeDependencies)
include(FluidizeWarnings)
include(FluidizeSimd)
include(FluidizeVersion)
include(CTest)

add_subdirectory(core)
add_subdirectory(kernels)
add_subdirectory(fluid)
add_subdirectory(coupling)
add_subdirectory(io)
add_subdirectory(apps)

if(FLUIDIZE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
