#!/usr/bin/env bash
# The main job: install what is missing, build the OpenMP preset, and pour the quick packing
# (examples/quick-packing.yaml) into out/quick-packing, replacing an earlier run's results there.
source "$(dirname "$0")/common.sh"
bash scripts/install-deps.sh
build_preset openmp >/dev/null
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-$(nproc)}
fluidize=build/openmp/apps/fluidize
"$fluidize" info
"$fluidize" run examples/quick-packing.yaml -o out/quick-packing --overwrite "$@"
