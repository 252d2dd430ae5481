#!/usr/bin/env bash
# Pours the seed's packings of examples/seed-packing-alpha-<alpha>.yaml and prints porosity,
# coordination number and orientation order per aspect ratio, from each run's summary.json: the
# seed's Fig. 2 (a W-shaped porosity with minima near alpha 0.75 and 1.5).
#   scripts/shape-packings.sh [--count N --width-dp W] [ALPHA ...]
# ALPHA from 0.25 0.5 0.75 1.0 1.5 2.0 2.5 3.0 3.5 (default: all). --count and --width-dp run a
# smaller variant of the same case (N particles in a box W d_p wide, the insertion cloud scaled to
# the same solids fraction): the seed's 18,000 in 60 d_p take about an hour per spheroid shape on
# two cores, 3000 in 20 d_p a few minutes.
# Environment: FLUIDIZE (the binary; default: build the openmp preset and use it),
# OUT (default out/), OMP_NUM_THREADS (default: all cores).
source "$(dirname "$0")/common.sh"
count=""
width_dp=""
alphas=()
while (($#)); do
  case $1 in
    --count) count=${2:?}; shift 2 ;;
    --width-dp) width_dp=${2:?}; shift 2 ;;
    -h|--help) sed -n '2,11s/^# \{0,1\}//p' "$0" >&2; exit 0 ;;
    -*) echo "shape-packings: unknown option '$1'" >&2; exit 2 ;;
    *) alphas+=("$1"); shift ;;
  esac
done
[[ -z $count || $count =~ ^[0-9]+$ ]] || { echo "shape-packings: --count must be a whole number" >&2; exit 2; }
[[ -z $width_dp || $width_dp =~ ^[0-9]+([.][0-9]+)?$ ]] || { echo "shape-packings: --width-dp must be a number" >&2; exit 2; }
[[ ${#alphas[@]} -gt 0 ]] || alphas=(0.25 0.5 0.75 1.0 1.5 2.0 2.5 3.0 3.5)
if [[ -z "${FLUIDIZE:-}" ]]; then
  build_preset openmp >/dev/null
  FLUIDIZE=build/openmp/apps/fluidize
fi
out=${OUT:-out}
mkdir -p "$out"
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-$(nproc)}
runs=()
for alpha in "${alphas[@]}"; do
  case=examples/seed-packing-alpha-$alpha.yaml
  [[ -f $case ]] || { echo "no such case: $case" >&2; exit 2; }
  name=seed-packing-alpha-$alpha
  if [[ -n $count || -n $width_dp ]]; then
    # The same case, N particles in a box W d_p wide; the cloud's top scaled so that it holds the
    # seed's solids fraction (18,000 in 60 d_p up to 0.3 m).
    n=${count:-18000}
    w=${width_dp:-60}
    name=$name-n$n-w$w
    top=$(python3 -c "print(f'{0.005 + 0.295 * ($n / 18000) * (60 / $w):.4f}')")
    sed -e "s/^  - count: 18000/  - count: $n/" \
        -e "s/^  width: 0.060 .*/  width: $(python3 -c "print($w * 1e-3)")/" \
        -e "s/^  region_top: 0.300 .*/  region_top: $top/" \
        -e "s/^name: .*/name: $name/" "$case" >"$out/$name.yaml"
    case=$out/$name.yaml
  fi
  echo "== $case -> $out/$name" >&2
  start=$SECONDS
  "$FLUIDIZE" run "$case" -o "$out/$name" -q
  echo "   $((SECONDS - start)) s wall" >&2
  runs+=("$alpha:$out/$name")
done
python3 - "${runs[@]}" <<'PY'
import json, sys
print("| alpha | status | particles | porosity | coordination | order parameter | simulated [s] | wall [s] |")
print("|---|---|---|---|---|---|---|---|")
for run in sys.argv[1:]:
    alpha, path = run.split(":", 1)
    with open(f"{path}/summary.json") as f:
        s = json.load(f)
    p = s.get("packing", {})
    ok = p.get("valid")
    por = f"{p['porosity']:.4f} +- {p['porosity_standard_error']:.4f}" if ok else "n/a"
    coord = f"{p['coordination_number']:.2f}" if ok else "n/a"
    order = f"{p['order_parameter']:.3f}" if ok else "n/a"
    print(f"| {alpha} | {s['status']} | {s['particles']} | {por} | {coord} | {order} "
          f"| {s['simulated_time_s']:.3f} | {s['wall_time_s']:.0f} |")
PY
