#!/usr/bin/env bash
# Killed with SIGKILL at random moments and restarted from its checkpoint each time, a run ends
# bitwise equal to the same run uninterrupted: checkpoint and timeseries.csv.
# Usage: kill_and_restart_loop.sh FLUIDIZE COMPARE CASE WORKDIR
set -euo pipefail
fluidize=$1 compare=$2 case=$3 work=$4
rm -rf "$work" && mkdir -p "$work"
export OMP_NUM_THREADS=2 OMP_PROC_BIND=false
steps=40000
sed 's/^output:/output:\n  checkpoint_interval: 0.005/' "$case" >"$work/case.yaml"
"$fluidize" run "$work/case.yaml" -o "$work/straight" -q --max-steps $steps >/dev/null 2>&1
RANDOM=17
kills=0
for round in $(seq 1 40); do
  args=(--overwrite)
  [[ -f "$work/killed/checkpoint.h5" ]] && args=(--restart "$work/killed/checkpoint.h5")
  "$fluidize" run "$work/case.yaml" -o "$work/killed" -q --max-steps $steps "${args[@]}" >"$work/out" 2>"$work/err" &
  pid=$!
  sleep "0.$((2 + RANDOM % 6))"
  if kill -KILL "$pid" 2>/dev/null; then
    wait "$pid" 2>/dev/null || true
    kills=$((kills + 1))
    [[ $kills -lt 6 ]] && continue
  fi
  wait "$pid" 2>/dev/null || true
  # After six kills, or when the run finished first: run to the end.
  args=(--overwrite)
  [[ -f "$work/killed/checkpoint.h5" ]] && args=(--restart "$work/killed/checkpoint.h5")
  grep -q '"status": "stopped_max_steps"' "$work/killed/summary.json" 2>/dev/null && break
  "$fluidize" run "$work/case.yaml" -o "$work/killed" -q --max-steps $steps "${args[@]}" >"$work/out" 2>"$work/err" ||
    { echo "the last restart failed"; cat "$work/err"; exit 1; }
  break
done
"$compare" "$work/straight/checkpoint.h5" "$work/killed/checkpoint.h5" || { echo "final states differ after $kills kills"; exit 1; }
cmp "$work/straight/timeseries.csv" "$work/killed/timeseries.csv" || { echo "timeseries.csv differs after $kills kills"; exit 1; }
echo "bitwise equal after $kills kills"
