#!/usr/bin/env bash
# Builds a Kokkos release from its source tarball (upstream's kokkos-X.Y.ZZ.tar.gz or .tar.xz,
# e.g. Kokkos 4.6.01) and installs it into the same cache as scripts/build-kokkos.sh, keyed by
# version and backend, so later builds skip it. The project's default stays Debian's 3.4.01;
# this one is chosen with -DFLUIDIZE_KOKKOS_SOURCE=TARBALL (scripts/test-kokkos4.sh does).
#
#   scripts/build-kokkos-release.sh openmp|serial TARBALL     prints the install prefix on stdout
#
# openmp is the OpenMP backend alone (the project's kernels and tests are then built once, for
# it); serial the Serial backend. CUDA with a 4.x release is not built here yet.
set -euo pipefail

backend=${1:-openmp}
tarball=${2:?usage: build-kokkos-release.sh openmp|serial TARBALL}
log() { echo "build-kokkos-release: $*" >&2; }
[[ -f "$tarball" ]] || { log "no Kokkos source tarball at '$tarball'"; exit 1; }
name=$(basename "$tarball")
version=$(sed -n 's/^kokkos-\([0-9][0-9.]*[0-9]\)\.tar\.\(gz\|xz\)$/\1/p' <<<"$name")
[[ -n "$version" ]] || { log "'$name' is not named kokkos-X.Y.ZZ.tar.gz or .tar.xz"; exit 1; }
cache=${FLUIDIZE_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/fluidize}
prefix="$cache/kokkos-$version-$backend"

if [[ -f "$prefix/lib/cmake/Kokkos/KokkosConfig.cmake" ]]; then
  echo "$prefix"
  exit 0
fi

cmake_args=(-DCMAKE_CXX_STANDARD=17 -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$prefix"
            -DKokkos_ENABLE_TESTS=OFF -DKokkos_ENABLE_EXAMPLES=OFF)
case "$backend" in
  openmp) cmake_args+=(-DKokkos_ENABLE_OPENMP=ON -DKokkos_ENABLE_SERIAL=OFF) ;;
  serial) cmake_args+=(-DKokkos_ENABLE_SERIAL=ON) ;;
  *) log "backend '$backend': openmp or serial (CUDA with a Kokkos release: not yet)"; exit 2 ;;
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
source "$(dirname "$0")/kokkos-install.sh"
install_kokkos "$src" "$prefix" "kokkos-$version-$backend" "$version ($backend)" "${cmake_args[@]}" || exit 1
rm -rf "$src"
echo "$prefix"
