#include "core/runtime_info.hpp"

#include <Kokkos_Core.hpp>
#include <sstream>
#include <string>

#include "core/lanes.hpp"
#include "fluidize_version.hpp"

namespace fluidize {
namespace {

#if defined(KOKKOS_ENABLE_CUDA)
// The architecture of the code the device actually runs: its own SASS, or an older one's PTX
// compiled by the driver (then the kernels lack the newer device's tuning).
int cuda_kernel_arch() {
  Kokkos::View<int, Kokkos::CudaSpace> arch("cuda_kernel_arch");
  Kokkos::parallel_for(
      "cuda_kernel_arch", Kokkos::RangePolicy<Kokkos::Cuda>(0, 1), KOKKOS_LAMBDA(int) {
        int compiled = 0;  // the host pass sees the same captures as the device pass
#if defined(__CUDA_ARCH__)
        compiled = __CUDA_ARCH__;
#endif
        arch() = compiled;
      });
  int host = 0;
  Kokkos::deep_copy(host, arch);
  return host;
}
#endif

}  // namespace

RuntimeInfo query_runtime_info() {
  RuntimeInfo info;
  info.fluidize_version = version;
  info.git_commit = git_commit;
  std::ostringstream kv;
  kv << KOKKOS_VERSION / 10000 << '.' << KOKKOS_VERSION / 100 % 100 << '.' << KOKKOS_VERSION % 100;
  info.kokkos_version = kv.str();
#if defined(KOKKOS_ENABLE_SERIAL)
  info.enabled_backends.push_back("Serial");
#endif
#if defined(KOKKOS_ENABLE_OPENMP)
  info.enabled_backends.push_back("OpenMP");
#endif
#if defined(KOKKOS_ENABLE_CUDA)
  info.enabled_backends.push_back("Cuda");
#endif
  info.default_execution_space = Kokkos::DefaultExecutionSpace::name();
  info.concurrency = Kokkos::DefaultExecutionSpace().concurrency();
#if FLUIDIZE_HOST_LANES
  info.host_simd_lanes = lanes::width;
  info.host_simd = std::string(lanes::width == 8 ? "AVX-512" : lanes::width == 4 ? "AVX2" : "SSE2") + ", " + std::to_string(lanes::width) + " lanes";
#else
  info.host_simd = "none (scalar host kernels)";
#endif
  std::ostringstream details;
#if defined(KOKKOS_ENABLE_CUDA)
  Kokkos::Cuda().print_configuration(details, false);
  info.device_kernel_arch = cuda_kernel_arch();
#endif
#if defined(FLUIDIZE_CUDA_FMAD)
  info.device_fma = true;
#endif
  info.device_details = details.str();
  return info;
}

std::string format_runtime_info(const RuntimeInfo& info) {
  std::ostringstream os;
  os << "Fluidize " << info.fluidize_version << " (commit " << info.git_commit << ")\n";
  os << "Kokkos " << info.kokkos_version << "\n";
  os << "Backends:";
  for (const auto& b : info.enabled_backends) os << ' ' << b;
  os << "\nDefault execution space: " << info.default_execution_space << "\n";
  os << "Threads: " << info.concurrency << "\n";
  os << "Host SIMD: " << info.host_simd << "\n";
  os << "Devices: " << (info.device_details.empty() ? std::string("none (host backends only)\n") : info.device_details);
  if (info.device_kernel_arch > 0) {
    os << "Device kernels: sm_" << info.device_kernel_arch / 10 << ", multiply-add contraction "
       << (info.device_fma ? "on (FLUIDIZE_CUDA_FMAD)" : "off") << "\n";
  }
  return os.str();
}

}  // namespace fluidize
