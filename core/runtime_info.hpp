#pragma once
// What this build and this process run on: version, Kokkos, backends, threads, devices.
#include <string>
#include <vector>

namespace fluidize {

struct RuntimeInfo {
  std::string fluidize_version;
  std::string git_commit;
  std::string kokkos_version;
  std::vector<std::string> enabled_backends;
  std::string default_execution_space;
  int concurrency = 0;  // threads on a host backend, resident threads on a device
  int host_simd_lanes = 1;  // doubles per register in the host kernels' lanes (core/lanes.hpp)
  std::string host_simd;    // e.g. "AVX2, 4 lanes"
  std::string device_details;
  int device_kernel_arch = 0;  // __CUDA_ARCH__ the device runs (900 = sm_90); 0 without a GPU
  bool device_fma = false;     // device code may contract multiply-adds (FLUIDIZE_CUDA_FMAD)
};

// Valid only between Kokkos::initialize and Kokkos::finalize.
RuntimeInfo query_runtime_info();

std::string format_runtime_info(const RuntimeInfo& info);

}  // namespace fluidize
