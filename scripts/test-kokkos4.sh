#!/usr/bin/env bash
# The project against a Kokkos 4 release (OpenMP): builds that Kokkos once into the cache
# (scripts/build-kokkos-release.sh), the project's unit tests against it in build/kokkos4, and
# runs them on two threads. The default build stays on Debian's Kokkos 3.4.01; this proves the
# code compiles and passes with 4.x too.
#
#   scripts/test-kokkos4.sh [TARBALL]     (default: $FLUIDIZE_KOKKOS4_SOURCE)
source "$(dirname "$0")/common.sh"
tarball=${1:-${FLUIDIZE_KOKKOS4_SOURCE:-}}
if [[ -z "$tarball" || ! -f "$tarball" ]]; then
  echo "test-kokkos4: give a Kokkos 4 release tarball (kokkos-4.6.01.tar.xz from github.com/kokkos/kokkos/releases)" >&2
  exit 2
fi
bash scripts/install-deps.sh
echo "== configure and build: kokkos4 (unit tests)" >&2
cmake -S . -B build/kokkos4 -G Ninja -DCMAKE_BUILD_TYPE=Release -DFLUIDIZE_KOKKOS_BACKEND=openmp \
  -DFLUIDIZE_KOKKOS_SOURCE="$(realpath "$tarball")" >build-kokkos4.configure.log 2>&1 ||
  { cat build-kokkos4.configure.log >&2; exit 1; }
grep -q "Fluidize: Kokkos 4\." build-kokkos4.configure.log ||
  { echo "test-kokkos4: the build did not pick up a Kokkos 4:" >&2; grep "Fluidize: Kokkos" build-kokkos4.configure.log >&2; exit 1; }
cmake --build build/kokkos4 --target fluidize_unit_tests -j "$(nproc)"
ctest --test-dir build/kokkos4 -L '^openmp$' -R '_2t$' -j 1 --timeout 900 --output-on-failure
