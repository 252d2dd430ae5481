#!/usr/bin/env bash
# Builds Kokkos 3.4.01 from Debian's trilinos 13.2.0 source package and installs it
# into a cache outside the clone, keyed by version and backend, so later builds skip it.
#
#   scripts/build-kokkos.sh openmp|serial        prints the install prefix on stdout
#   scripts/build-kokkos.sh cuda [ARCH]          ARCH: compute capability, 90 (H100) by default
#
# The mirror is read from the system's own apt source list at run time; no host is
# written here. apt verifies the signed checksums of what it downloads.
set -euo pipefail

backend=${1:-openmp}
arch=${2:-90}
version=3.4.01
trilinos=13.2.0-4
cache=${FLUIDIZE_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/fluidize}
flavour=$backend
[[ "$backend" != cuda ]] || flavour="cuda-sm$arch"
prefix="$cache/kokkos-$version-$flavour"
log() { echo "build-kokkos: $*" >&2; }
source "$(dirname "$0")/kokkos-cuda.sh"

if [[ -f "$prefix/lib/cmake/Kokkos/KokkosConfig.cmake" ]]; then
  echo "$prefix"
  exit 0
fi

src="$cache/src/kokkos-$version"
if [[ ! -f "$src/CMakeLists.txt" ]]; then
  work="$cache/apt-src"
  mkdir -p "$work/lists/partial" "$work/parts"
  system_list=$(ls /etc/apt/sources.list.d/debian.sources 2>/dev/null || true)
  if [[ -n "$system_list" ]]; then
    # deb822: keep the main archive's stanza, as deb-src, bookworm only.
    awk 'BEGIN{RS=""; ORS="\n\n"} /Suites:.*bookworm/ && !/security/' "$system_list" |
      sed -e 's/^Types:.*/Types: deb-src/' -e 's/^Suites:.*/Suites: bookworm/' >"$work/parts/src.sources"
  else
    grep -E '^deb .* bookworm[[:space:]]' /etc/apt/sources.list | head -n1 |
      sed -e 's/^deb /deb-src /' >"$work/parts/src.list"
  fi
  apt_opts=(-o Dir::Etc::SourceList=/dev/null -o "Dir::Etc::SourceParts=$work/parts"
            -o "Dir::State::Lists=$work/lists" -o Debug::NoLocking=1)
  log "downloading trilinos $trilinos source (once)"
  apt-get "${apt_opts[@]}" update -qq >&2
  (cd "$work" && apt-get "${apt_opts[@]}" source --download-only "trilinos=$trilinos" >&2)
  mkdir -p "$cache/src"
  tar -xzf "$work"/trilinos_13.2.0.orig.tar.gz -C "$cache/src" --wildcards '*/packages/kokkos/*'
  rm -rf "$src"
  mv "$cache/src"/*/packages/kokkos "$src"
  rm -rf "$cache/src"/Trilinos* "$cache/src"/trilinos* "$work"/*.tar.* "$work"/*.dsc
fi

cmake_args=(-DKokkos_ENABLE_SERIAL=ON -DCMAKE_CXX_STANDARD=17 -DCMAKE_BUILD_TYPE=Release
            -DCMAKE_INSTALL_PREFIX="$prefix" -DKokkos_ENABLE_TESTS=OFF)
case "$backend" in
  openmp) cmake_args+=(-DKokkos_ENABLE_OPENMP=ON) ;;
  serial) ;;
  cuda)
    arch_option=$(kokkos_cuda_arch_option 3 "$arch") || exit 2
    build_src="$cache/src/kokkos-$version-cuda13"
    rm -rf "$build_src" && cp -r "$src" "$build_src"
    # CUDA 13's cuda_fp16.h no longer fits Kokkos 3.4's half_t: leave half_t out.
    sed -i '0,/^#if /s//#if 0 \&\& /' "$build_src/core/src/Cuda/Kokkos_Cuda_Half.hpp"
    patch_for_cuda13 "$build_src/core/src/Cuda/Kokkos_CudaSpace.cpp" \
'    CUDA_SAFE_CALL(cudaMemPrefetchAsync(ptr, bytes, space.cuda_device(),
                                        space.cuda_stream()));' \
'    cudaMemLocation location;
    location.type = cudaMemLocationTypeDevice;
    location.id = space.cuda_device();
    CUDA_SAFE_CALL(cudaMemPrefetchAsync(ptr, bytes, location, 0, space.cuda_stream()));' || exit 1
    # 3.4 knows no Hopper: one option and one flag, as Kokkos 4 has them.
    sed -i -e '/^KOKKOS_ARCH_OPTION(AMPERE86 /a KOKKOS_ARCH_OPTION(HOPPER90        GPU  "NVIDIA Hopper generation CC 9.0")' \
           -e '/^CHECK_CUDA_ARCH(AMPERE86  sm_86)/a CHECK_CUDA_ARCH(HOPPER90  sm_90)' \
           "$build_src/cmake/kokkos_arch.cmake"
    grep -q 'CHECK_CUDA_ARCH(HOPPER90' "$build_src/cmake/kokkos_arch.cmake" ||
      { log "could not add HOPPER90 to $build_src/cmake/kokkos_arch.cmake"; exit 1; }
    # 3.4 aborts unless the kernels' major architecture equals the device's; Kokkos 4 accepts
    # any older one (the driver compiles its PTX), and so does this build.
    instance="$build_src/core/src/Cuda/Kokkos_Cuda_Instance.cpp"
    sed -i 's/if (compiled_major != cudaProp.major || compiled_minor > cudaProp.minor) {/if (compiled_major > cudaProp.major || (compiled_major == cudaProp.major \&\& compiled_minor > cudaProp.minor)) {/' "$instance"
    grep -q 'if (compiled_major > cudaProp.major ||' "$instance" ||
      { log "could not relax the architecture check in $instance"; exit 1; }
    set_wrapper_default_arch "$build_src/bin/nvcc_wrapper" "$arch" || exit 1
    src="$build_src"
    cmake_args+=(-DKokkos_ENABLE_CUDA=ON -DKokkos_ENABLE_CUDA_LAMBDA=ON "-DKokkos_ARCH_$arch_option=ON"
                 -DCMAKE_CXX_COMPILER="$src/bin/nvcc_wrapper" "-DCMAKE_CXX_FLAGS=-arch=sm_$arch")
    export PATH=/usr/local/cuda/bin:$PATH
    ;;
  *) echo "build-kokkos: unknown backend '$backend' (openmp, serial or cuda)" >&2; exit 2 ;;
esac

source "$(dirname "$0")/kokkos-install.sh"
install_kokkos "$src" "$prefix" "kokkos-$flavour" "$version ($flavour)" "${cmake_args[@]}" || exit 1
echo "$prefix"
