#!/usr/bin/env bash
# `fluidize experiment` with a grid: a series per aspect ratio, each poured once and run at its
# points, the series' results and the campaign table (a row per series) written; a rerun reruns
# nothing; --point K picks the K-th run across the series; sizes scale the case's lengths and
# Hamaker constants set the material's; snapshot_interval reaches every point; a bad grid is
# refused naming the key.
# Usage: experiment_grid.sh FLUIDIZE GRID_EXPERIMENT WORKDIR
set -euo pipefail
fluidize=$1 experiment=$2 work=$3
cases=$(dirname "$experiment")
rm -rf "$work" && mkdir -p "$work"
fail() { echo "$1"; cat "$work/err" 2>/dev/null; exit 1; }
export OMP_NUM_THREADS=1

"$fluidize" experiment "$experiment" -o "$work/a" --jobs 2 >"$work/out" 2>"$work/err" || fail "the experiment failed"
for s in alpha_1 alpha_1.5; do
  [[ $(wc -l <"$work/a/series/$s/results.csv") -eq 3 ]] || fail "series $s lacks a row per point"
  grep -q '"started_from_packing"' "$work/a/series/$s/points/u_0.30000/summary.json" ||
    fail "series $s did not start from its packing"
done
grep -q 'aspect_ratio: 1.5' "$work/a/series/alpha_1.5/packing.yaml" || fail "the alpha 1.5 packing is not of alpha 1.5"
grep -q 'aspect_ratio: 1.5' "$work/a/series/alpha_1.5/points/u_0.80000/case.yaml" || fail "its points are not either"
grep -q 'snapshot_interval: 0.002' "$work/a/series/alpha_1.5/points/u_0.80000/case.yaml" ||
  fail "the experiment's snapshot_interval is not in its points' cases"
[[ $(ls "$work"/a/series/alpha_1.5/points/u_0.80000/particles_*.h5 | wc -l) -ge 3 ]] || fail "the points kept no snapshots"
if /usr/bin/python3 -c 'import json' 2>/dev/null; then
  /usr/bin/python3 - "$work/a/series/alpha_1.5/points/u_0.80000/summary.json" <<'PY' || fail "the point's structure summary"
import json, sys
s = json.load(open(sys.argv[1]))
w = s["structure"]
# A point held until steady: the structure covers the snapshots of its steady window.
assert s["status"] != "steady" or (w["snapshots"] >= 1 and w["window_s"][1] <= s["simulated_time_s"] + 1e-12), w
PY
fi
[[ "$(cut -d, -f1,2 "$work/a/campaign.csv" | tail -n +2 | tr '\n' ' ')" == "alpha_1,1 alpha_1.5,1.5 " ]] ||
  fail "campaign.csv lacks a row per series: $(cat "$work/a/campaign.csv")"
grep -q '"eq11_fit"' "$work/a/campaign.json" || fail "campaign.json lacks the eq. 11 fit"
grep -q -- '--array=0-3' "$work/a/slurm.sh" || fail "slurm.sh lacks the four runs"
grep -q "series alpha_1.5: points: 2" "$work/out" || fail "the summary does not name the series"
if /usr/bin/python3 -c 'import numpy, matplotlib' 2>/dev/null; then
  [[ -s "$work/a/series/alpha_1.5/pressure_drop_vs_velocity.png" ]] || fail "no series figure"
  [[ -s "$work/a/fig13_umf_vs_alpha.png" && -s "$work/a/fig02_packed_porosity_vs_alpha.png" ]] || fail "no campaign figures"
fi
before=$(stat -c %Y.%s "$work"/a/series/*/points/*/checkpoint.h5)
"$fluidize" experiment "$experiment" -o "$work/a" --no-plot >/dev/null 2>"$work/err" || fail "the rerun failed"
grep -q "4 point(s), 4 done already; running 0 run" "$work/err" || fail "the rerun did not skip the finished points"
[[ "$before" == "$(stat -c %Y.%s "$work"/a/series/*/points/*/checkpoint.h5)" ]] || fail "the rerun touched finished points"

# --point 3: the second series' second point, with its packing and nothing else.
"$fluidize" experiment "$experiment" -o "$work/b" --point 3 --no-plot >/dev/null 2>"$work/err" || fail "--point 3 failed"
[[ -f "$work/b/series/alpha_1.5/points/u_0.80000/.experiment-done" && -f "$work/b/series/alpha_1.5/packing/.experiment-done" ]] ||
  fail "--point 3 did not run alpha 1.5 at 0.8 m/s"
[[ ! -e "$work/b/series/alpha_1/packing/checkpoint.h5" && ! -e "$work/b/series/alpha_1.5/points/u_0.30000" ]] ||
  fail "--point 3 ran more than its point"

# Sizes and Hamaker constants, the cases only (--collect runs nothing): 0.5 mm halves the box.
sizes="$work/sizes.yaml"
sed "s|^packing: .*|packing: $cases/packing.yaml|; s|^gas_case: .*|gas_case: $cases/gas.yaml|; /^grid:/,\$d" "$experiment" >"$sizes"
printf 'grid:\n  diameters: [0.5e-3, 1.0e-3]\n  hamaker_constants: [0, 2.1e-21]\n' >>"$sizes"
"$fluidize" experiment "$sizes" -o "$work/c" --collect >/dev/null 2>"$work/err" || fail "the size grid failed"
[[ "$(ls "$work/c/series" | tr '\n' ' ')" == "d_1000um-A_0 d_1000um-A_2.1e-21 d_500um-A_0 d_500um-A_2.1e-21 " ]] ||
  fail "the size grid's series: $(ls "$work/c/series")"
/usr/bin/python3 - "$work/c/series/d_500um-A_2.1e-21/packing.yaml" <<'PY' || fail "the 0.5 mm case is not scaled"
import sys
text = open(sys.argv[1]).read()
def value(key):
    line = next(l for l in text.splitlines() if l.strip().startswith(key + ":"))
    return float(line.split(":")[1])
problems = [f"{k} {value(k)} != {v}" for k, v in (("diameter", 0.5e-3), ("width", 0.006), ("thickness", 0.003),
            ("height", 0.03), ("region_bottom", 0.001), ("hamaker_constant", 2.1e-21))
            if abs(value(k) - v) > 1e-12 * v]
sys.exit("; ".join(problems) or None)
PY

bad() {  # bad NAME GRID_LINES MESSAGE: the grid refused with exit 2 and the message
  sed "s|^packing: .*|packing: $cases/packing.yaml|; s|^gas_case: .*|gas_case: $cases/gas.yaml|; /^grid:/,\$d" "$experiment" >"$work/$1.yaml"
  printf "$2" >>"$work/$1.yaml"
  rc=0
  "$fluidize" experiment "$work/$1.yaml" -o "$work/$1" >/dev/null 2>"$work/err" || rc=$?
  [[ $rc -eq 2 ]] && grep -q -- "$3" "$work/err" || fail "$1: expected exit 2 and '$3', got $rc"
}
bad unknown 'grid:\n  sizes: [1e-3]\n' "grid.sizes: unknown key"
bad negative 'grid:\n  aspect_ratios: [1.0, -2]\n' "grid.aspect_ratios\[1\]: must be positive"
bad repeated 'grid:\n  hamaker_constants: [0, 0]\n' "grid.hamaker_constants\[1\]: repeats an earlier value"
bad empty 'grid: {}\n' "grid: give at least one list"
echo "experiment grid ok"
