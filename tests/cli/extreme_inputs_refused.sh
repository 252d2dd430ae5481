#!/usr/bin/env bash
# Times that overflow a step count and finite values at the edge of double precision are refused
# with exit 2 naming the key they come from, before anything is written.
# Usage: extreme_inputs_refused.sh FLUIDIZE CASE WORKDIR
set -euo pipefail
fluidize=$1 case=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
n=0
refused() {  # refused SED_EXPRESSION EXPECTED_TEXT
  n=$((n + 1))
  sed "$1" "$case" >"$work/case-$n.yaml"
  rc=0
  "$fluidize" run "$work/case-$n.yaml" -o "$work/out-$n" -q --max-steps 10 >"$work/out" 2>"$work/err" || rc=$?
  [[ $rc -eq 2 ]] || { echo "'$1': expected exit 2, got $rc"; cat "$work/err"; exit 1; }
  grep -q -- "$2" "$work/err" || { echo "'$1': the message lacks '$2'"; cat "$work/err"; exit 1; }
  [[ ! -e "$work/out-$n" ]] || { echo "'$1': the refused run created its output directory"; exit 1; }
}
refused 's/end_time: .*/end_time: 1e14/' "time.end_time: .* steps of dt .* above the limit"
refused 's/end_time: .*/end_time: 1.0\n  dt: 1e-300/' "time.end_time: .* above the limit .*check time.dt"
refused 's/^output:/output:\n  snapshot_interval: 1e14/' "output.snapshot_interval: .* above the limit"
refused 's/^output:/output:\n  checkpoint_interval: 1e14/' "output.checkpoint_interval: .* above the limit"
refused 's/density: .*/density: 1e-300/' "particles\[0\].density: .* outside the range of double precision"
refused 's/youngs_modulus: .*/youngs_modulus: 1e-300/' "material.youngs_modulus: dt = .* more than the smallest semi-axis"
refused '$a gravity: [0, 0, -1e300]' "gravity: a fall .* above 1000 m/s"
echo "$n extreme inputs refused"
