# Sourced by scripts/build-kokkos.sh and scripts/build-kokkos-release.sh: configure, build and
# install one Kokkos source tree, its logs in the cache.
#   install_kokkos SRC PREFIX LOGNAME DESCRIPTION CMAKE_ARG...   (needs $cache and log())
install_kokkos() {
  local src=$1 prefix=$2 logname=$3 what=$4
  shift 4
  local build="$cache/build/$(basename "$prefix")"
  rm -rf "$build"
  log "configuring Kokkos $what"
  cmake -S "$src" -B "$build" -G Ninja "$@" >"$cache/$logname-configure.log" 2>&1 ||
    { tail -n 40 "$cache/$logname-configure.log" >&2; return 1; }
  log "building Kokkos $what"
  cmake --build "$build" --target install -j"$(nproc)" >"$cache/$logname-build.log" 2>&1 ||
    { tail -n 40 "$cache/$logname-build.log" >&2; return 1; }
  rm -rf "$build"
}
