#!/usr/bin/env bash
# Pours the cohesive packings of examples/cohesive-packing-<size>.yaml (2000 spheres of the seed's
# material, A_H = 2.1e-21 J) and prints porosity, coordination number and the pairs held by van
# der Waals alone (gap in (0, h_max)) per size, from each run's summary.json. The seed's Fig. 2
# trend: porosity rises as the size falls.
#   scripts/cohesive-packings.sh [SIZE ...]   sizes from d25um d50um d100um d1mm (default: all)
# Environment: FLUIDIZE (the binary; default: build the openmp preset and use it),
# OUT (default out/), OMP_NUM_THREADS (default: all cores).
source "$(dirname "$0")/common.sh"
sizes=("$@")
[[ ${#sizes[@]} -gt 0 ]] || sizes=(d1mm d100um d50um d25um)
if [[ -z "${FLUIDIZE:-}" ]]; then
  build_preset openmp >/dev/null
  FLUIDIZE=build/openmp/apps/fluidize
fi
out=${OUT:-out}
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-$(nproc)}
for size in "${sizes[@]}"; do
  case=examples/cohesive-packing-$size.yaml
  [[ -f $case ]] || { echo "no such case: $case" >&2; exit 2; }
  echo "== $case -> $out/cohesive-packing-$size" >&2
  start=$SECONDS
  "$FLUIDIZE" run "$case" -o "$out/cohesive-packing-$size" -q
  echo "   $((SECONDS - start)) s wall" >&2
done
python3 - "$out" "${sizes[@]}" <<'PY'
import json, sys
out, sizes = sys.argv[1], sys.argv[2:]
print("| d_p | status | porosity | coordination | contacts | cohesive-only pairs | h_max [m] | steps | wall [s] |")
print("|---|---|---|---|---|---|---|---|---|")
for size in sizes:
    with open(f"{out}/cohesive-packing-{size}/summary.json") as f:
        s = json.load(f)
    p, d = s.get("packing", {}), s["diagnostics"]
    por = f"{p['porosity']:.4f} +- {p['porosity_standard_error']:.4f}" if p.get("valid") else "n/a"
    coord = f"{p['coordination_number']:.2f}" if p.get("valid") else "n/a"
    print(f"| {size[1:]} | {s['status']} | {por} | {coord} | {d['contacts']} | {d['cohesive_pairs']} "
          f"| {s['cohesion']['h_max_m']:.3g} | {s['steps']} | {s['wall_time_s']:.0f} |")
PY
