#!/usr/bin/env bash
# `fluidize experiment`: pours once, runs every point from the packing (two at a time), writes the
# table; run again, it reruns nothing (the finished points' files unchanged); a point interrupted
# after its first checkpoint continues from it and ends bitwise equal to the uninterrupted point.
# A bad experiment file is refused naming the key.
# Usage: experiment_resume.sh FLUIDIZE COMPARE EXPERIMENT WORKDIR
set -euo pipefail
fluidize=$1 compare=$2 experiment=$3 work=$4
rm -rf "$work" && mkdir -p "$work"
fail() { echo "$1"; cat "$work/err" 2>/dev/null; exit 1; }
export OMP_NUM_THREADS=1

"$fluidize" experiment "$experiment" -o "$work/a" --jobs 2 >"$work/out" 2>"$work/err" || fail "the experiment failed"
[[ $(wc -l <"$work/a/results.csv") -eq 4 ]] || fail "results.csv lacks a row per point"
grep -q '"umf"' "$work/a/results.json" || fail "results.json lacks U_mf"
grep -q 'Abrahamsen-Geldart' "$work/out" || fail "no correlations printed"
grep -q -- '--array=0-2' "$work/a/slurm.sh" || fail "slurm.sh lacks the job array"
for p in "$work"/a/points/*/; do grep -q '"started_from_packing"' "$p/summary.json" || fail "$p did not start from the packing"; done
# Each point's gas starts on the packing's bed: its first bed height (twice the particles' mean
# height) is the packing's last snapshot's.
if /usr/bin/python3 -c 'import h5py' 2>/dev/null; then
  snapshot=$(ls "$work"/a/packing/particles_*.h5 | tail -1)
  for p in "$work"/a/points/*/; do
    /usr/bin/python3 - "$snapshot" "$p/timeseries.csv" <<'PY' || fail "$p: its gas did not start on the packing's bed"
import csv, sys, h5py
z = h5py.File(sys.argv[1], "r")["position"][:, 2]
first = next(csv.DictReader(open(sys.argv[2])))
expected, got = 2 * z.mean(), float(first["bed_height"])
sys.exit(0 if abs(got - expected) <= 1e-9 * expected else f"bed height {got}, the packing's {expected}")
PY
  done
fi
if /usr/bin/python3 -c 'import numpy, matplotlib' 2>/dev/null; then
  [[ -s "$work/a/pressure_drop_vs_velocity.png" && -s "$work/a/pressure_drop_vs_time.png" ]] || fail "no figures drawn"
fi

before=$(stat -c %Y.%s "$work"/a/points/*/checkpoint.h5 "$work"/a/packing/checkpoint.h5)
sleep 1
"$fluidize" experiment "$experiment" -o "$work/a" --jobs 2 --no-plot >"$work/out2" 2>"$work/err" || fail "the rerun failed"
grep -q "3 done already; running 0 run" "$work/err" || fail "the rerun did not skip the finished points"
[[ "$before" == "$(stat -c %Y.%s "$work"/a/points/*/checkpoint.h5 "$work"/a/packing/checkpoint.h5)" ]] ||
  fail "the rerun touched finished points"

# An interrupted point: the packing and one point's case as the experiment left them, the point
# run to its first checkpoint only (as a run killed after it would be), then the experiment again.
mkdir -p "$work/b/points"
cp -r "$work/a/packing" "$work/b/packing"
point=$(basename "$(ls -d "$work"/a/points/*/ | head -1)")
mkdir -p "$work/b/points/$point"
cp "$work/a/points/$point/case.yaml" "$work/b/points/$point/"
"$fluidize" run "$work/b/points/$point/case.yaml" -o "$work/b/points/$point" -q --from "$work/b/packing/checkpoint.h5" \
  --max-steps 600 >/dev/null 2>"$work/err" || fail "the partial point failed"
"$fluidize" experiment "$experiment" -o "$work/b" --point 0 --no-plot >"$work/out3" 2>"$work/err" || fail "the resumed experiment failed"
grep -q "restarted from" "$work/b/points/$point/run.log" || fail "the interrupted point did not continue from its checkpoint"
"$compare" "$work/a/points/$point/checkpoint.h5" "$work/b/points/$point/checkpoint.h5" ||
  fail "the continued point differs from the uninterrupted one"
cmp -s "$work/a/points/$point/timeseries.csv" "$work/b/points/$point/timeseries.csv" || fail "its time series differs"

bad="$work/bad.yaml"
sed "s|^packing: .*|packing: $(dirname "$experiment")/packing.yaml|; s|^gas_case: .*|gas_case: $(dirname "$experiment")/gas.yaml|; s|^steady_window: .*|steady_window: -1|" \
  "$experiment" >"$bad"
rc=0
"$fluidize" experiment "$bad" -o "$work/c" >/dev/null 2>"$work/err" || rc=$?
[[ $rc -eq 2 ]] || fail "a bad experiment file: expected exit 2, got $rc"
grep -q "steady_window: must be positive" "$work/err" || fail "the message does not name steady_window"
# Velocities as multiples of a correlation's U_mf: Wen-Yu gives 0.334009 m/s for these 1 mm spheres.
relative="$work/relative.yaml"
sed "s|^packing: .*|packing: $(dirname "$experiment")/packing.yaml|; s|^gas_case: .*|gas_case: $(dirname "$experiment")/gas.yaml|; s|^velocities: .*|velocities_over_umf: [0.5, 1.0]\numf_correlation: wen_yu|" \
  "$experiment" >"$relative"
"$fluidize" experiment "$relative" -o "$work/d" --packing-only >/dev/null 2>"$work/err" || fail "the relative experiment failed"
grep -q -- "--array=0-1" "$work/d/slurm.sh" || fail "the relative experiment lacks its two points"
"$fluidize" experiment "$relative" -o "$work/d" --point 1 --no-plot >/dev/null 2>"$work/err" || fail "its point 1 failed"
[[ -f "$work/d/points/u_0.33401/.experiment-done" && ! -e "$work/d/points/u_0.16700" ]] ||
  fail "--point 1 did not run the velocity 1.0 x 0.334009 m/s alone: $(ls "$work/d/points")"
sed -i 's/umf_correlation: wen_yu/umf_correlation: wenyu/' "$relative"
rc=0
"$fluidize" experiment "$relative" -o "$work/d" >/dev/null 2>"$work/err" || rc=$?
[[ $rc -eq 2 ]] && grep -q "umf_correlation: 'wenyu' is not one of" "$work/err" || fail "a bad correlation name: exit $rc"
# The ramp protocol: one run up the velocities and down again from the packing, a row per level,
# each level held until steady (at most ramp_hold).
ramp="$work/ramp.yaml"
sed "s|^packing: .*|packing: $(dirname "$experiment")/packing.yaml|; s|^gas_case: .*|gas_case: $(dirname "$experiment")/gas.yaml|; s|^steady_window: .*|steady_window: 0.0015\nprotocol: ramp\nramp_hold: 0.008|" \
  "$experiment" >"$ramp"
"$fluidize" experiment "$ramp" -o "$work/e" --no-plot >/dev/null 2>"$work/err" || fail "the ramp experiment failed"
[[ "$(cut -d, -f1,2 "$work/e/results.csv" | tail -n +2 | tr '\n' ' ')" == "up,0.2 up,0.4 up,0.8 down,0.4 down,0.2 " ]] ||
  fail "the ramp's levels are not up 0.2, 0.4, 0.8 and down 0.4, 0.2: $(cut -d, -f1,2 "$work/e/results.csv" | tr '\n' ' ')"
grep -q '"protocol": "ramp' "$work/e/results.json" || fail "results.json does not name the ramp"
grep -q '"started_from_packing"' "$work/e/ramp/summary.json" || fail "the ramp did not start from the packing"
grep -q "steady over" "$work/e/ramp/run.log" || fail "no ramp level ended once steady"
sed -i 's/^protocol: ramp/protocol: rampe/' "$ramp"
rc=0
"$fluidize" experiment "$ramp" -o "$work/e" >/dev/null 2>"$work/err" || rc=$?
[[ $rc -eq 2 ]] && grep -q "protocol: must be points" "$work/err" || fail "a bad protocol: exit $rc"
echo "experiment ok"
