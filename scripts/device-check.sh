#!/usr/bin/env bash
# The GPU check in one command on a GPU node that has a CUDA driver but none of this machine's
# packages and no network, prepared here:
#
#   scripts/device-check.sh prepare [cuda|openmp] [BUNDLE]     on the build machine
#   BUNDLE/device-check.sh run [RESULTS]                        on the GPU node
#
# prepare builds the CUDA binaries (scripts/build-cuda.sh; FLUIDIZE_CUDA_ARCH, default 90 =
# H100/H200), the OpenMP build for the CPU references, and gathers in BUNDLE (default
# build/device-check): the fluidize binary (also one built with FLUIDIZE_CUDA_FMAD=ON, unless
# DEVICE_CHECK_FMAD=0), the CUDA unit-test binaries, every shared library they load but the
# driver (glibc and its loader included, so the node's own system does not matter), the cases,
# the CPU's forces of three states and the CPU run of a short fluidized case, and the poured
# 18,000-spheroid bench bed. `openmp` gathers the OpenMP binaries instead: a rehearsal of the
# run step on this machine.
#
# run writes RESULTS (default $OUT if set, else BUNDLE/results): info.txt, tests.txt,
# forces-*.txt, statistics.txt, bench-*.txt and summary.md, and exits 1 if a check failed.
# Steps run in order of importance, each under its own time limit, so a cut-short call still
# returns what was done.
set -uo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
cases=(spheres spheroids cohesive)
declare -A state_steps=([spheres]=60000 [spheroids]=60000 [cohesive]=100000)

prepare() {
  set -e
  local backend=${1:-cuda}
  source "$here/common.sh"  # cd to the repository root
  local bundle=${2:-build/device-check}
  local build
  case "$backend" in
    cuda) bash scripts/build-cuda.sh >&2; build=build/cuda ;;
    openmp) build=build/openmp ;;
    *) echo "device-check: backend '$backend': cuda or openmp" >&2; exit 2 ;;
  esac
  build_preset openmp >&2
  local cpu=build/openmp/apps/fluidize
  # The bench bed is poured once into a cache beside the bundle: it depends on the case only.
  local beds="$bundle.beds"
  rm -rf "$bundle" && mkdir -p "$bundle"/{bin,tests,lib/glibc,data,beds,source} "$beds"
  # What the unit tests read (FLUIDIZE_SOURCE_DIR): the examples and the documented case file.
  cp -r examples "$bundle/source/" && mkdir "$bundle/source/docs" && cp docs/*.md "$bundle/source/docs/"

  echo "== CPU references (OpenMP, 2 threads)" >&2
  export OMP_NUM_THREADS=2
  for c in "${cases[@]}" fluidized; do
    mkdir -p "$bundle/data/$c" && cp "examples/device-check/$c.yaml" "$bundle/data/$c/case.yaml"
  done
  for c in "${cases[@]}"; do
    local d="$bundle/data/$c"
    "$cpu" run "$d/case.yaml" -o "$d/run" --max-steps "${state_steps[$c]}" -q >&2
    mv "$d/run/checkpoint.h5" "$d/state.h5" && rm -rf "$d/run"
    "$cpu" forces "$d/case.yaml" "$d/state.h5" -o "$d/cpu-forces.h5" >&2
  done
  "$cpu" run "$bundle/data/fluidized/case.yaml" -o "$bundle/data/fluidized/cpu" -q >&2
  find "$bundle/data/fluidized/cpu" -type f ! -name timeseries.csv ! -name summary.json -delete
  "$cpu" bench --alpha 2.5 --particles 18000 --steps 10 --bed-dir "$beds" >&2
  cp "$beds"/*.h5 "$bundle/beds/"

  echo "== gathering the $backend binaries" >&2
  cp "$build/apps/fluidize" "$bundle/bin/fluidize"
  if [[ "$backend" == cuda && "${DEVICE_CHECK_FMAD:-1}" != 0 ]]; then
    cmake --preset cuda -B build/cuda-fmad -DFLUIDIZE_CUDA_FMAD=ON >build-cuda-fmad.configure.log 2>&1 ||
      { cat build-cuda-fmad.configure.log >&2; exit 1; }
    cmake --build build/cuda-fmad --target fluidize -j "$(nproc)" >&2
    cp build/cuda-fmad/apps/fluidize "$bundle/bin/fluidize-fmad"
  fi
  find "$build/tests" -maxdepth 1 -type f -name "test_*_$backend" -exec cp {} "$bundle/tests/" \;
  strip --strip-unneeded "$bundle"/bin/* "$bundle"/tests/*
  # Every library the binaries load, resolved here; glibc apart, used only where the node's own
  # is too old for these binaries. The driver (libcuda) is the node's.
  local lib
  for lib in $(ldd "$bundle"/bin/* "$bundle"/tests/* | awk '/=> \// {print $3} /^\t\/lib64/ {print $1}' | sort -u); do
    case "$(basename "$lib")" in
      libcuda.so*) ;;
      ld-linux*|libc.so*|libm.so*|libdl.so*|libpthread.so*|librt.so*|libresolv.so*) cp -L "$lib" "$bundle/lib/glibc/" ;;
      *) cp -L "$lib" "$bundle/lib/" ;;
    esac
  done
  cp "$here/device-check.sh" "$here/compare-run-statistics.py" "$bundle/"
  git rev-parse --short=12 HEAD >"$bundle/commit" 2>/dev/null || echo unknown >"$bundle/commit"
  echo "$backend" >"$bundle/backend"
  # Compressed, the binaries take a fifth of their room (a CUDA build's tests alone are over
  # 64 MiB); run unpacks them with Python's tarfile (no xz needed on the node).
  tar -C "$bundle" -cf - bin tests lib data beds source | xz -T0 -6 >"$bundle/payload.tar.xz"
  rm -rf "$bundle"/{bin,tests,lib,data,beds,source}
  local size
  size=$(du -sm "$bundle" | cut -f1)
  echo "device-check: bundle $bundle, $size MiB ($(find "$bundle" -type f | wc -l) files)" >&2
  if ((size >= 64)); then
    echo "device-check: the bundle is over 64 MiB, more than a GPU node's copy takes" >&2
    exit 1
  fi
}

# ---------------------------------------------------------------------------------------------
run() {
  local bundle=$here
  local results=${1:-${OUT:-$bundle/results}}
  if [[ ! -d "$bundle/bin" ]]; then
    python3 -c 'import sys, tarfile; tarfile.open(sys.argv[1]).extractall(sys.argv[2])' \
      "$bundle/payload.tar.xz" "$bundle" || { echo "device-check: cannot unpack $bundle/payload.tar.xz" >&2; exit 1; }
  fi
  mkdir -p "$results"
  results=$(cd "$results" && pwd)
  local backend
  backend=$(cat "$bundle/backend")
  local summary="$results/summary.md"
  local failures=0
  : >"$summary"
  note() { echo "$*" | tee -a "$summary"; }
  with_limit() {  # with_limit SECONDS CMD...: the command, stopped after SECONDS
    local limit=$1
    shift
    if command -v timeout >/dev/null; then timeout --kill-after=10 "$limit" "$@"; else "$@"; fi
  }

  # The bundle's libraries; the bundled glibc and its loader only where the node's cannot run
  # the binaries (an older glibc than the build machine's).
  export LD_LIBRARY_PATH="$bundle/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
  launcher=()
  if ! "$bundle/bin/fluidize" --version >/dev/null 2>"$results/native.err"; then
    launcher=("$bundle/lib/glibc/ld-linux-x86-64.so.2" --library-path "$bundle/lib/glibc:$LD_LIBRARY_PATH")
    "${launcher[@]}" "$bundle/bin/fluidize" --version >/dev/null ||
      { note "device-check: the fluidize binary runs neither natively nor with the bundled glibc:"; cat "$results/native.err"; exit 1; }
  fi
  fz() { "${launcher[@]}" "$bundle/bin/fluidize" "$@"; }
  export FLUIDIZE_SOURCE_DIR=$bundle/source

  note "# Device check: $backend binaries of commit $(cat "$bundle/commit"), $(date -u +%Y-%m-%dT%H:%MZ)"
  note ""
  note "Launcher: ${launcher[*]:-native}"
  if command -v nvidia-smi >/dev/null; then
    nvidia-smi --query-gpu=name,compute_cap,driver_version,memory.total --format=csv,noheader >"$results/gpu.txt" 2>&1
    note "GPU: $(cat "$results/gpu.txt")"
  fi
  note ""

  # 1. What the binary runs on.
  if fz info >"$results/info.txt" 2>&1; then
    note "## info"
    note '```'
    grep -E "^(Fluidize|Kokkos|Backends|Default|Device kernels)" "$results/info.txt" | tee -a "$summary"
    note '```'
  else
    note "## info: FAILED (see info.txt)"
    failures=$((failures + 1))
  fi

  # 2. One force evaluation of three states against the CPU's.
  note ""
  note "## GPU vs CPU: forces and torques of one evaluation (tolerance: max |difference| <= 1e-9 x rms)"
  for c in "${cases[@]}"; do
    local d="$bundle/data/$c"
    if with_limit 120 "${launcher[@]}" "$bundle/bin/fluidize" forces "$d/case.yaml" "$d/state.h5" \
        -o "$results/forces-$c.h5" --compare "$d/cpu-forces.h5" --tolerance 1e-9 >"$results/forces-$c.txt" 2>&1; then
      note "- $c: agree"
    else
      note "- $c: DIFFER or failed (forces-$c.txt)"
      failures=$((failures + 1))
    fi
    grep "^| \(force\|torque\)" "$results/forces-$c.txt" | sed 's/^/  /' | tee -a "$summary"
  done

  # 3. The unit tests, each binary on its own.
  note ""
  note "## unit tests ($backend)"
  : >"$results/tests.txt"
  local t passed=0 failed=0
  for t in "$bundle"/tests/test_*; do
    local start=$SECONDS
    if with_limit 180 "${launcher[@]}" "$t" >>"$results/tests.txt" 2>&1; then
      passed=$((passed + 1))
    else
      failed=$((failed + 1))
      note "- $(basename "$t"): FAILED"
    fi
    echo "$(basename "$t"): $((SECONDS - start)) s" >>"$results/tests-time.txt"
  done
  note "- $passed binaries passed, $failed failed (tests.txt, tests-time.txt)"
  failures=$((failures + failed))

  # 4. A short fluidized run: its time averages against the CPU run's.
  note ""
  note "## GPU vs CPU: statistics of a short fluidized run"
  local start=$SECONDS
  if with_limit 240 "${launcher[@]}" "$bundle/bin/fluidize" run "$bundle/data/fluidized/case.yaml" \
      -o "$results/fluidized" -q --overwrite >"$results/fluidized.log" 2>&1; then
    note "(run: $((SECONDS - start)) s wall)"
    if python3 "$bundle/compare-run-statistics.py" "$results/fluidized" "$bundle/data/fluidized/cpu" \
        >"$results/statistics.txt" 2>&1; then
      note "- agree"
    else
      note "- DIFFER (statistics.txt)"
      failures=$((failures + 1))
    fi
    tee -a "$summary" <"$results/statistics.txt"
  else
    note "- the run failed (fluidized.log)"
    failures=$((failures + 1))
  fi

  # 5. Speed: settled spheroids (alpha 2.5, 1 mm), 18,000 and 56 x 18,000 = 1,008,000, DEM alone
  # and coupled on the seed's grid (20 x 160 cells, one column of cells across each copy).
  note ""
  note "## bench"
  local bench_common=(--alpha 2.5 --particles 18000 --bed-dir "$bundle/beds")
  local name args
  for name in dem-18k coupled-18k dem-1m coupled-1m dem-18k-fmad dem-1m-fmad; do
    case "$name" in
      dem-18k) args=(--steps 2000) ;;
      coupled-18k) args=(--steps 2000 --gas-velocity 0.5) ;;
      dem-1m) args=(--steps 500 --tile-y 56) ;;
      coupled-1m) args=(--steps 500 --tile-y 56 --gas-velocity 0.5) ;;
      dem-18k-fmad) args=(--steps 2000) ;;
      dem-1m-fmad) args=(--steps 500 --tile-y 56) ;;
    esac
    local binary="$bundle/bin/fluidize"
    if [[ "$name" == *-fmad ]]; then
      binary="$bundle/bin/fluidize-fmad"
      [[ -x "$binary" ]] || continue
    fi
    if with_limit 150 "${launcher[@]}" "$binary" bench "${bench_common[@]}" "${args[@]}" >"$results/bench-$name.txt" \
        2>"$results/bench-$name.err"; then
      note "### $name"
      tee -a "$summary" <"$results/bench-$name.txt"
    else
      note "### $name: failed or cut short (bench-$name.err)"
      failures=$((failures + 1))
    fi
  done

  note ""
  note "device-check: $failures check(s) failed"
  ((failures == 0))
}

case "${1:-}" in
  prepare) shift; prepare "$@" ;;
  run) shift; run "$@" ;;
  *) echo "usage: device-check.sh prepare [cuda|openmp] [BUNDLE] | run [RESULTS]" >&2; exit 2 ;;
esac
