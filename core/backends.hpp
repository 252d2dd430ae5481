#pragma once
// The execution spaces Fluidize compiles its kernels for. Library code is templated on the
// execution space and instantiated once per enabled backend, so the tests can run every
// kernel on every backend while the app uses Kokkos' default.
#include <Kokkos_Core.hpp>

// A CUDA build runs its kernels on the device only (its tests are the CUDA ones, the host
// builds test Serial), so Serial, there only as the host space, gets no instantiations:
// they were half of that build's compile time.
#if defined(KOKKOS_ENABLE_SERIAL) && !defined(KOKKOS_ENABLE_CUDA)
#define FLUIDIZE_INSTANTIATE_SERIAL(M) M(Kokkos::Serial)
#else
#define FLUIDIZE_INSTANTIATE_SERIAL(M)
#endif
#if defined(KOKKOS_ENABLE_OPENMP)
#define FLUIDIZE_INSTANTIATE_OPENMP(M) M(Kokkos::OpenMP)
#else
#define FLUIDIZE_INSTANTIATE_OPENMP(M)
#endif
#if defined(KOKKOS_ENABLE_CUDA)
#define FLUIDIZE_INSTANTIATE_CUDA(M) M(Kokkos::Cuda)
#else
#define FLUIDIZE_INSTANTIATE_CUDA(M)
#endif

// FLUIDIZE_FOR_EACH_BACKEND(M) expands M(ExecSpace) for every enabled backend.
#define FLUIDIZE_FOR_EACH_BACKEND(M) \
  FLUIDIZE_INSTANTIATE_SERIAL(M)     \
  FLUIDIZE_INSTANTIATE_OPENMP(M)     \
  FLUIDIZE_INSTANTIATE_CUDA(M)
