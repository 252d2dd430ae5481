#!/usr/bin/env bash
# A pour in still gas ends once the bed is at rest, with every particle in the box, and the
# particles meet no faster than the gas lets them fall: the fastest approach stays below the
# Stokes speed (0.102 m/s at 50 um), where a pour in vacuum from the same height meets at up to
# the fall's 0.166 m/s (0.151 m/s measured with the gas section removed).
# Usage: still_gas_pour.sh FLUIDIZE CASE WORKDIR
set -euo pipefail
fluidize=$1 case=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
export OMP_NUM_THREADS=2 OMP_PROC_BIND=false
fail() { echo "$1"; cat "$work/err" 2>/dev/null; exit 1; }
"$fluidize" run "$case" -o "$work/still" -q >/dev/null 2>"$work/err" || fail "the still-gas pour failed"
summary="$work/still/summary.json"
grep -q '"status": "settled"' "$summary" || fail "the still-gas pour did not end settled: $(grep '"status"' "$summary")"
grep -q '"particles": 150,' "$summary" || fail "particles lost"
grep -q '"outside_domain": 0' "$summary" || fail "particles left the box"
grep -q '"approach_speed_source": "gas"' "$summary" || fail "the step was not sized for the gas"
value() { sed -n "s/.*\"$1\": \\([0-9.e+-]*\\).*/\\1/p" "$2" | head -1; }
approach=$(value max_approach_speed_m_s "$summary")
awk -v a="$approach" 'BEGIN { exit !(a > 0.001 && a < 0.102) }' ||
  fail "fastest approach $approach m/s: a pour in still gas should meet below the Stokes speed"
echo "still gas: fastest approach $approach m/s (a fall from the region top: 0.166 m/s)"
