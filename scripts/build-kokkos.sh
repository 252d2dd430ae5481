#!/usr/bin/env bash
# Builds Kokkos 3.4.01 from Debian's trilinos 13.2.0 source package and installs it
# into a cache outside the clone, keyed by version and backend, so later builds skip it.
#
#   scripts/build-kokkos.sh openmp|cuda     prints the install prefix on stdout
#
# The mirror is read from the system's own apt source list at run time; no host is
# written here. apt verifies the signed checksums of what it downloads.
set -euo pipefail

backend=${1:-openmp}
version=3.4.01
trilinos=13.2.0-4
cache=${FLUIDIZE_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/fluidize}
prefix="$cache/kokkos-$version-$backend"
log() { echo "build-kokkos: $*" >&2; }

# Kokkos 3.4's nvcc_wrapper defaults to sm_35, which CUDA 13 rejects; sm_80 code carries PTX
# that newer GPUs (H100) compile at load time.
fix_wrapper_arch() { sed -i 's/^default_arch="sm_35"/default_arch="sm_80"/' "$1"; }

if [[ -f "$prefix/lib/cmake/Kokkos/KokkosConfig.cmake" ]]; then
  [[ "$backend" != cuda ]] || fix_wrapper_arch "$prefix/bin/nvcc_wrapper"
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
    build_src="$cache/src/kokkos-$version-cuda13"
    if [[ ! -d "$build_src" ]]; then
      cp -r "$src" "$build_src"
      # CUDA 13's cuda_fp16.h no longer fits Kokkos 3.4's half_t: leave half_t out.
      half="$build_src/core/src/Cuda/Kokkos_Cuda_Half.hpp"
      sed -i '0,/^#if /s//#if 0 \&\& /' "$half"
      # cudaMemPrefetchAsync takes a cudaMemLocation and flags since CUDA 13.
      space="$build_src/core/src/Cuda/Kokkos_CudaSpace.cpp"
      python3 - "$space" <<'PY'
import sys
path = sys.argv[1]
text = open(path).read()
old = """    CUDA_SAFE_CALL(cudaMemPrefetchAsync(ptr, bytes, space.cuda_device(),
                                        space.cuda_stream()));"""
new = """#if CUDART_VERSION >= 13000
    cudaMemLocation location;
    location.type = cudaMemLocationTypeDevice;
    location.id = space.cuda_device();
    CUDA_SAFE_CALL(cudaMemPrefetchAsync(ptr, bytes, location, 0, space.cuda_stream()));
#else
""" + old + "\n#endif"
if old not in text:
    sys.exit("build-kokkos: cudaMemPrefetchAsync call not found in " + path)
open(path, "w").write(text.replace(old, new))
PY
    fi
    fix_wrapper_arch "$build_src/bin/nvcc_wrapper"
    src="$build_src"
    cmake_args+=(-DKokkos_ENABLE_CUDA=ON -DKokkos_ENABLE_CUDA_LAMBDA=ON -DKokkos_ARCH_AMPERE80=ON
                 -DCMAKE_CXX_COMPILER="$src/bin/nvcc_wrapper" -DCMAKE_CXX_FLAGS=-arch=sm_80)
    export PATH=/usr/local/cuda/bin:$PATH
    ;;
  *) echo "build-kokkos: unknown backend '$backend' (openmp, serial or cuda)" >&2; exit 2 ;;
esac

source "$(dirname "$0")/kokkos-install.sh"
install_kokkos "$src" "$prefix" "kokkos-$backend" "$version ($backend)" "${cmake_args[@]}" || exit 1
echo "$prefix"
