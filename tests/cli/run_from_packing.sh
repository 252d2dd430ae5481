#!/usr/bin/env bash
# A run from a packing (--from) continues that packing's state bit for bit with the clock at
# zero: pouring 4000 steps equals pouring 2000 and running 2000 more from that checkpoint under a
# case that differs only in its times. A packing whose case differs in particles, material, box or
# gravity is refused with exit 2 naming what differs; --from with --restart is refused.
# Usage: run_from_packing.sh FLUIDIZE COMPARE CASE WORKDIR
set -euo pipefail
fluidize=$1 compare=$2 case=$3 work=$4
rm -rf "$work" && mkdir -p "$work"
export OMP_NUM_THREADS=2 OMP_PROC_BIND=false
fail() { echo "$1"; cat "$work/err" 2>/dev/null; exit 1; }
"$fluidize" run "$case" -o "$work/straight" -q --max-steps 4000 >/dev/null 2>"$work/err" || fail "straight run failed"
"$fluidize" run "$case" -o "$work/packing" -q --max-steps 2000 >/dev/null 2>"$work/err" || fail "packing run failed"
sed 's/end_time: .*/end_time: 0.5/' "$case" >"$work/later.yaml"
"$fluidize" run "$work/later.yaml" -o "$work/from" -q --from "$work/packing/checkpoint.h5" --max-steps 2000 \
  >/dev/null 2>"$work/err" || fail "the run from the packing failed"
grep -q "from the packing" "$work/err" || fail "the run did not say where it started"
grep -q "\"started_from_packing\": \"$work/packing/checkpoint.h5\"" "$work/from/summary.json" || fail "summary.json lacks the packing"
# The clock and the approach-speed monitor start afresh in the new run; the state continues.
"$compare" --ignore time,step,max_approach_speed "$work/straight/checkpoint.h5" "$work/from/checkpoint.h5" ||
  fail "the run from the packing did not continue it bitwise"
approach=$(sed -n 's/.*"max_approach_speed_m_s": \([0-9.e+-]*\).*/\1/p' "$work/from/summary.json")
straight=$(sed -n 's/.*"max_approach_speed_m_s": \([0-9.e+-]*\).*/\1/p' "$work/straight/summary.json")
awk -v a="$approach" -v s="$straight" 'BEGIN { exit !(a > 0 && a <= s) }' ||
  fail "the run from the packing monitors its own approach speeds ($approach m/s; the straight run $straight)"
grep -q '"steps": 2000,' "$work/from/summary.json" || fail "the clock did not start at zero"

refused() {  # refused SED_EXPRESSION EXPECTED_TEXT
  sed "$1" "$case" >"$work/other.yaml"
  rc=0
  "$fluidize" run "$work/other.yaml" -o "$work/refused" -q --from "$work/packing/checkpoint.h5" --max-steps 10 \
    >/dev/null 2>"$work/err" || rc=$?
  [[ $rc -eq 2 ]] || fail "'$1': expected exit 2, got $rc"
  grep -q -- "$2" "$work/err" || fail "'$1': the message lacks '$2'"
}
refused 's/density: .*/density: 2500/' "differs from this case in particles\[0\].density (packing 1349.5, this case 2500)"
refused 's/youngs_modulus: .*/youngs_modulus: 2.0e7/' "material.youngs_modulus"
refused 's/width: .*/width: 0.013/' "domain.width"
refused 's/count: .*/count: 301/' "particles\[0\].count (packing 300, this case 301)"
rc=0
"$fluidize" run "$case" -o "$work/both" -q --from "$work/packing/checkpoint.h5" --restart "$work/packing/checkpoint.h5" \
  >/dev/null 2>"$work/err" || rc=$?
[[ $rc -eq 2 ]] || fail "--from with --restart: expected exit 2, got $rc"
echo "run from a packing ok"
