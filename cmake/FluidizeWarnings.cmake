# fluidize_project_target(T): the warning, sanitizer and include settings every Fluidize
# target shares. Warnings are errors for project code, never for dependencies.
add_library(fluidize_options INTERFACE)
target_include_directories(fluidize_options INTERFACE "${PROJECT_SOURCE_DIR}" "${PROJECT_BINARY_DIR}/generated")
# Eigen is host-only here (set-up, analysis, test oracles); without this nvcc compiles its
# __host__ __device__ annotations and rejects some.
target_compile_definitions(fluidize_options INTERFACE EIGEN_NO_CUDA)
if(FLUIDIZE_CUDA)
  # nvcc_wrapper forwards host flags through -Xcompiler; keep them to what it understands.
  # nvcc_wrapper hands -W flags to the host compiler; device-side diagnostics go through cudafe.
  # 20011-20015: a __host__ function called from __device__ or __host__ __device__ code.
  target_compile_options(fluidize_options INTERFACE -Wall -Wextra)
  foreach(_diag 20011 20012 20013 20014 20015)
    target_compile_options(fluidize_options INTERFACE "SHELL:-Xcudafe --diag_error=${_diag}")
  endforeach()
  # Multiply-add contraction, the project's policy on every backend: none by default. The host
  # code is built as the CPU builds are; on the device nvcc would fuse a*b+c into one rounding,
  # so a GPU run would leave the CPU run's trajectory from the first contact on. With
  # FLUIDIZE_CUDA_FMAD=ON it may (faster, results no longer the CPU's up to the math library).
  option(FLUIDIZE_CUDA_FMAD "Let nvcc contract multiply-adds in device code (faster; results leave the CPU build's)" OFF)
  target_compile_options(fluidize_options INTERFACE -fno-math-errno -ffp-contract=off)
  if(FLUIDIZE_CUDA_FMAD)
    target_compile_definitions(fluidize_options INTERFACE FLUIDIZE_CUDA_FMAD)
  else()
    target_compile_options(fluidize_options INTERFACE --fmad=false)
  endif()
  if(FLUIDIZE_WERROR)
    target_compile_options(fluidize_options INTERFACE -Werror)
  endif()
else()
  target_compile_options(fluidize_options INTERFACE -Wall -Wextra -Wshadow -Wnon-virtual-dtor -Wpedantic)
  # The laws combine their masks with & and | so that one expression serves bool masks (one item)
  # and lane masks (core/simd.hpp); Clang flags & on two bools.
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    target_compile_options(fluidize_options INTERFACE -Wno-bitwise-instead-of-logical)
  endif()
  # Nothing reads errno: without this every sqrt carries a branch to libm for negative input.
  # No contraction into fused multiply-adds, even where a user's flags enable FMA: the host SIMD
  # lanes (core/lanes.hpp) must compute the scalar code's bits, and GCC contracts the two forms
  # in different places.
  target_compile_options(fluidize_options INTERFACE -fno-math-errno -ffp-contract=off)
  if(FLUIDIZE_WERROR)
    target_compile_options(fluidize_options INTERFACE -Werror)
  endif()
endif()
if(FLUIDIZE_SANITIZE)
  target_compile_options(fluidize_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                    -fno-sanitize-recover=undefined)
  target_link_options(fluidize_options INTERFACE -fsanitize=address,undefined)
endif()

function(fluidize_project_target target)
  target_link_libraries(${target} PUBLIC fluidize_options)
endfunction()
