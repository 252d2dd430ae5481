#!/usr/bin/env bash
# The structure outputs of a coupled run: in each snapshot the per-particle gas force sums to the
# gas force on all particles that timeseries.csv reports at that time, its drag and pressure parts
# add up to it and their sums match the drag column; the cluster labels agree with the
# timeseries' cluster counts; summary.json has the structure, over the steady window for a run
# held until steady; `fluidize render` draws it.
# Usage: structure_outputs.sh FLUIDIZE CASE WORKDIR
set -euo pipefail
fluidize=$1 case=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
fail() { echo "$1"; cat "$work/err" 2>/dev/null; exit 1; }
OMP_NUM_THREADS=2 "$fluidize" run "$case" -o "$work/run" -q --max-steps 6000 >"$work/out" 2>"$work/err" ||
  fail "the run failed"
if ! /usr/bin/python3 -c 'import numpy, h5py, matplotlib' 2>/dev/null; then
  echo "structure_outputs: needs /usr/bin/python3 with numpy, h5py and matplotlib"
  exit 77
fi
/usr/bin/python3 - "$work/run" <<'PY' || exit 1
import csv, glob, json, sys
import h5py, numpy as np
run = sys.argv[1]
rows = list(csv.DictReader(open(f"{run}/timeseries.csv")))
times = np.array([float(r["time"]) for r in rows])
checked = exact = 0
for path in sorted(glob.glob(f"{run}/particles_*.h5")):
    with h5py.File(path) as f:
        if "gas_force" not in f:
            continue
        t = float(f.attrs["time"])
        # The gas force is held between gas steps: the last row at or before t reports it.
        row = rows[int(np.searchsorted(times, t, side="right")) - 1]
        g = f["gas_force"][()]
        total = float(row["gas_force_z"])
        assert abs(g[:, 2].sum() - total) <= 1e-9 * abs(total), (path, g[:, 2].sum(), total)
        if "gas_drag_force" in f:
            d, p = f["gas_drag_force"][()], f["gas_pressure_force"][()]
            assert np.abs(d + p - g).max() <= 1e-12 * np.abs(g).max(), path
            drag = float(row["drag_force_z"])
            assert abs(d[:, 2].sum() - drag) <= 1e-9 * abs(drag), (path, d[:, 2].sum(), drag)
        if float(row["time"]) == t:
            exact += 1
            for kind in ("contact", "bond"):
                _, counts = np.unique(f[f"{kind}_cluster"][()], return_counts=True)
                assert (counts >= 2).sum() == int(float(row[f"{kind}_clusters"])), (path, kind)
                assert counts.max() == int(float(row[f"{kind}_cluster_max_size"])), (path, kind)
        checked += 1
assert checked >= 3 and exact >= 1, f"{checked} snapshots with gas, {exact} at a row's time"
s = json.load(open(f"{run}/summary.json"))["structure"]
assert s["snapshots"] >= 1 and "by_bond" in s and "chains" in s, s
print(f"structure_outputs: {checked} snapshots checked")
PY
# A run held until steady reports the structure over its steady window, not the gas phase's half.
hold_case=$(dirname "$case")/tiny-gas-hold.yaml
sed 's/^  progress_interval: 100$/  progress_interval: 100\n  snapshot_interval: 0.001/' "$hold_case" >"$work/hold.yaml"
OMP_NUM_THREADS=2 "$fluidize" run "$work/hold.yaml" -o "$work/hold" -q >"$work/hold.out" 2>"$work/err" ||
  fail "the held run failed"
from=$(sed -n 's/^fluidize: steady over t = \([0-9.e-]*\) \.\. .*/\1/p' "$work/err")
[[ -n "$from" ]] || fail "the held run did not end steady"
/usr/bin/python3 - "$work/hold/summary.json" "$from" <<'PY' || fail "the held run's structure window"
import json, sys
s = json.load(open(sys.argv[1]))["structure"]
start = float(sys.argv[2])
assert s["snapshots"] >= 1 and s["window_s"][0] >= start - 1e-12, (s["snapshots"], s["window_s"], start)
assert s["snapshots"] <= 5, f"{s['snapshots']} snapshots: more than the steady window holds"
PY
"$fluidize" render "$work/run" --color force_ratio -o "$work/bed.png" >"$work/render" 2>&1 || fail "render failed"
[[ -s "$work/bed.png" ]] || fail "render wrote no picture"
"$fluidize" render "$work/run" --color cluster --animate -o "$work/bed.gif" >>"$work/render" 2>&1 || fail "render --animate failed"
[[ -s "$work/bed.gif" ]] || fail "render --animate wrote no animation"
if "$fluidize" render "$work/run" --color no_such_thing -o "$work/x.png" >"$work/bad" 2>&1; then fail "a bad --color was accepted"; fi
grep -q -- "--color no_such_thing" "$work/bad" || fail "the bad --color message does not name it: $(cat "$work/bad")"
echo "structure_outputs: ok"
