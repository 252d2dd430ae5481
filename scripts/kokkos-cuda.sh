# Sourced by scripts/build-kokkos.sh and scripts/build-kokkos-release.sh: what a CUDA Kokkos
# build needs on top of the host one. ARCH is a compute capability without the dot (80 = A100,
# 90 = H100/H200).
#   kokkos_cuda_arch_option VERSION_MAJOR ARCH   prints Kokkos' architecture name (HOPPER90)
#   patch_for_cuda13 FILE OLD NEW                NEW where CUDA >= 13, OLD kept for older toolkits
#   patch_kokkos4_for_cuda13 SRC                 the calls of Kokkos 4.6 whose signature CUDA 13 changed
#   set_wrapper_default_arch NVCC_WRAPPER ARCH   the architecture it compiles for unless told
kokkos_cuda_arch_option() {
  local major=$1 arch=$2 name=""
  case "$arch" in
    75) name=TURING75 ;;
    80) name=AMPERE80 ;; 86) name=AMPERE86 ;;
    # 3.4.01 predates Hopper: build-kokkos.sh teaches its CMake the one line it lacks.
    90) name=HOPPER90 ;;
    87) [[ $major -ge 4 ]] && name=AMPERE87 ;;
    89) [[ $major -ge 4 ]] && name=ADA89 ;;
    100) [[ $major -ge 4 ]] && name=BLACKWELL100 ;;
    120) [[ $major -ge 4 ]] && name=BLACKWELL120 ;;
  esac
  if [[ -z "$name" ]]; then
    echo "FLUIDIZE_CUDA_ARCH=$arch: Kokkos $major.x here builds 75 80 86 90$(
      [[ $major -ge 4 ]] && echo ' 87 89 100 120'); for another GPU give the nearest lower one (the driver compiles its PTX at load)" >&2
    return 1
  fi
  echo "$name"
}

# Both releases' nvcc_wrapper default to an architecture CUDA 13 no longer compiles (sm_35,
# sm_70).
set_wrapper_default_arch() {
  sed -i "s/^default_arch=\"sm_[0-9]*\"/default_arch=\"sm_$2\"/" "$1"
  grep -q "^default_arch=\"sm_$2\"" "$1" || { echo "kokkos-cuda: no default_arch in $1" >&2; return 1; }
}

# CUDA 13 changed some runtime signatures (cudaMemPrefetchAsync and cudaMemAdvise take a
# cudaMemLocation, cudaGraphAddDependencies edge data); both Kokkos releases predate it.
patch_for_cuda13() {
  python3 - "$@" <<'PY2'
import sys
path, old, new = sys.argv[1:4]
text = open(path).read()
patched = "#if CUDART_VERSION >= 13000\n" + new + "\n#else\n" + old + "\n#endif"
if patched in text:
    sys.exit(0)
if text.count(old) != 1:
    sys.exit("kokkos-cuda: expected one '" + old.strip().splitlines()[0] + "' in " + path)
open(path, "w").write(text.replace(old, patched))
PY2
}

patch_kokkos4_for_cuda13() {
  local instance="$1/core/src/Cuda/Kokkos_Cuda_Instance.hpp"
  patch_for_cuda13 "$instance" \
'    return cudaMemPrefetchAsync(devPtr, count, dstDevice,
                                get_input_stream(stream));' \
'    cudaMemLocation location{};
    location.type = cudaMemLocationTypeDevice;
    location.id = dstDevice;
    return cudaMemPrefetchAsync(devPtr, count, location, 0, get_input_stream(stream));' &&
  patch_for_cuda13 "$instance" \
'    return cudaMemAdvise(devPtr, count, advice, device);' \
'    cudaMemLocation location{};
    location.type = device == cudaCpuDeviceId ? cudaMemLocationTypeHost : cudaMemLocationTypeDevice;
    location.id = device;
    return cudaMemAdvise(devPtr, count, advice, location);' &&
  patch_for_cuda13 "$instance" \
'    return cudaGraphAddDependencies(graph, from, to, numDependencies);' \
'    return cudaGraphAddDependencies(graph, from, to, nullptr, numDependencies);'
}
