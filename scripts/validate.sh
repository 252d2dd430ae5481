#!/usr/bin/env bash
# The long physics validation, too long for CI: the full coarse-bed acceptance of the gas coupling
# (examples/coarse-bed-pressure-curve.yaml, 12,000 spheres, about 35 minutes on 2 cores; CI runs
# its short version) and the coarse-sphere experiment (U_mf and U_mb, about 5 minutes). Builds the
# openmp preset, runs the tests labelled `validation`, and adds a row with the date, the commit,
# the machine and the figures of the pressure curve to docs/validation.md (the experiment's are
# printed by its test and in build/openmp/tests/validation_coarse_experiment/results.json).
source "$(dirname "$0")/common.sh"
bash scripts/install-deps.sh
build_preset openmp
status=passed
ctest --preset validation || status=FAILED
summary=build/openmp/tests/validation_coarse_bed/summary.json
[[ -f "$summary" ]] || { echo "validate: no $summary: the run did not finish" >&2; exit 1; }
python3 - "$summary" "$status" "$(nproc)" >>docs/validation.md <<'PY'
import datetime, json, sys
s = json.load(open(sys.argv[1]))
lv = s["gas"]["sweep"]
p = s["provenance"]
fixed = ", ".join(f'{l["pressure_drop_over_drag_law"]:.3f}' for l in lv[:2])
top = lv[2]
print(f'| {datetime.date.today()} | {p["git_commit"]} | {p["threads"]} threads, {sys.argv[3]} cores | {fixed} | '
      f'{top["pressure_drop_over_bed_weight"]:.3f} | {top["floor_force_over_weight"]:.3f} | '
      f'{top["side_wall_force_over_weight"]:.3f} | {top["momentum_balance_residual_over_weight"]:.1e} | '
      f'{s["wall_time_s"]:.0f} s | {sys.argv[2]} |')
PY
tail -1 docs/validation.md
[[ $status == passed ]]
