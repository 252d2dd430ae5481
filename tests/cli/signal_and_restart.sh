#!/usr/bin/env bash
# A run stopped by SIGTERM writes a checkpoint, says how to continue, exits 143, and the
# restart goes on from there.  Usage: signal_and_restart.sh FLUIDIZE CASE WORKDIR
set -euo pipefail
fluidize=$1 case=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
export OMP_NUM_THREADS=1
"$fluidize" run "$case" -o "$work/out" >"$work/stdout" 2>"$work/stderr" &
pid=$!
# Wait until the run is past set-up (its time series has rows), then stop it.
for _ in $(seq 1 600); do
  [[ -f "$work/out/timeseries.csv" && $(wc -l <"$work/out/timeseries.csv") -ge 3 ]] && break
  sleep 0.1
done
kill -TERM "$pid"
rc=0
wait "$pid" || rc=$?
[[ $rc -eq 143 ]] || { echo "expected exit 143 (128 + SIGTERM) after SIGTERM, got $rc"; cat "$work/stderr"; exit 1; }
grep -q '"status": "interrupted_sigterm"' "$work/out/summary.json" || { echo "summary.json lacks the interrupted status"; exit 1; }
[[ -f "$work/out/checkpoint.h5" ]] || { echo "no checkpoint after SIGTERM"; exit 1; }
grep -q -- "--restart" "$work/stdout" || { echo "no restart hint printed"; cat "$work/stdout"; exit 1; }
step=$(sed -n 's/.*"steps": \([0-9]*\),/\1/p' "$work/out/summary.json")
"$fluidize" run "$case" -o "$work/out" --restart "$work/out/checkpoint.h5" --max-steps $((step + 200)) -q \
  >"$work/stdout2" 2>"$work/stderr2"
grep -q "restarted from" "$work/stderr2" || { echo "restart did not report its origin"; cat "$work/stderr2"; exit 1; }
grep -q "\"steps\": $((step + 200))," "$work/out/summary.json" || { echo "restart did not continue to step $((step + 200))"; exit 1; }
echo "signal and restart ok (stopped at step $step)"
