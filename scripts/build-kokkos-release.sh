#!/usr/bin/env bash
# Builds a Kokkos release from its source tarball (upstream's kokkos-X.Y.ZZ.tar.gz or .tar.xz,
# e.g. Kokkos 4.6.01) and installs it into the same cache as scripts/build-kokkos.sh, keyed by
# version and backend, so later builds skip it. The project's default stays Debian's 3.4.01;
# this one is chosen with -DFLUIDIZE_KOKKOS_SOURCE=TARBALL (scripts/test-kokkos4.sh does).
#
#   scripts/build-kokkos-release.sh openmp|serial TARBALL      prints the install prefix on stdout
#   scripts/build-kokkos-release.sh cuda TARBALL [ARCH]        ARCH: compute capability, 90 default
#
# openmp is the OpenMP backend alone (the project's kernels and tests are then built once, for
# it); serial the Serial backend; cuda the CUDA backend on a Serial host.
set -euo pipefail

backend=${1:-openmp}
tarball=${2:?usage: build-kokkos-release.sh openmp|serial|cuda TARBALL [ARCH]}
arch=${3:-90}
log() { echo "build-kokkos-release: $*" >&2; }
source "$(dirname "$0")/kokkos-cuda.sh"
[[ -f "$tarball" ]] || { log "no Kokkos source tarball at '$tarball'"; exit 1; }
name=$(basename "$tarball")
version=$(sed -n 's/^kokkos-\([0-9][0-9.]*[0-9]\)\.tar\.\(gz\|xz\)$/\1/p' <<<"$name")
[[ -n "$version" ]] || { log "'$name' is not named kokkos-X.Y.ZZ.tar.gz or .tar.xz"; exit 1; }
cache=${FLUIDIZE_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/fluidize}
flavour=$backend
[[ "$backend" != cuda ]] || flavour="cuda-sm$arch"
prefix="$cache/kokkos-$version-$flavour"

if [[ -f "$prefix/lib/cmake/Kokkos/KokkosConfig.cmake" ]]; then
  echo "$prefix"
  exit 0
fi

cmake_args=(-DCMAKE_CXX_STANDARD=17 -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$prefix"
            -DKokkos_ENABLE_TESTS=OFF -DKokkos_ENABLE_EXAMPLES=OFF)
case "$backend" in
  openmp) cmake_args+=(-DKokkos_ENABLE_OPENMP=ON -DKokkos_ENABLE_SERIAL=OFF) ;;
  serial) cmake_args+=(-DKokkos_ENABLE_SERIAL=ON) ;;
  cuda)
    arch_option=$(kokkos_cuda_arch_option "${version%%.*}" "$arch") || exit 2
    cmake_args+=(-DKokkos_ENABLE_SERIAL=ON -DKokkos_ENABLE_CUDA=ON "-DKokkos_ARCH_$arch_option=ON")
    export PATH=/usr/local/cuda/bin:$PATH
    ;;
  *) log "backend '$backend': openmp, serial or cuda"; exit 2 ;;
esac

src="$cache/src/kokkos-$version"
rm -rf "$src" && mkdir -p "$src"
# Upstream's tarballs hold the tree at the top level or under kokkos-X.Y.ZZ/.
tar -xf "$tarball" -C "$src"
if [[ ! -f "$src/CMakeLists.txt" ]]; then
  inner=$(find "$src" -mindepth 2 -maxdepth 2 -name CMakeLists.txt -printf '%h\n' | head -n1)
  [[ -n "$inner" ]] || { log "no CMakeLists.txt in $tarball"; exit 1; }
  tmp="$src.tmp" && mv "$inner" "$tmp" && rm -rf "$src" && mv "$tmp" "$src"
fi
if [[ "$backend" == cuda ]]; then
  # Kokkos 4's CMake compiles CUDA through its nvcc_wrapper; 4.6.01 predates CUDA 13.
  cmake_args+=(-DCMAKE_CXX_COMPILER="$src/bin/nvcc_wrapper")
  set_wrapper_default_arch "$src/bin/nvcc_wrapper" "$arch" || exit 1
  patch_kokkos4_for_cuda13 "$src" || exit 1
fi
source "$(dirname "$0")/kokkos-install.sh"
install_kokkos "$src" "$prefix" "kokkos-$version-$flavour" "$version ($flavour)" "${cmake_args[@]}" || exit 1
rm -rf "$src"
echo "$prefix"
