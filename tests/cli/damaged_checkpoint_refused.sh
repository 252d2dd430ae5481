#!/usr/bin/env bash
# A restart refuses a damaged checkpoint with exit 2, naming the array, and runs nothing:
# NaN in the torque, an infinite angular momentum, a quaternion that is not a rotation, two
# particles with one id, a shape the case does not have, a contact of a particle that is not there.
# Usage: damaged_checkpoint_refused.sh FLUIDIZE DAMAGE_CHECKPOINT CASE WORKDIR
set -euo pipefail
fluidize=$1 damage=$2 case=$3 work=$4
rm -rf "$work" && mkdir -p "$work"
export OMP_NUM_THREADS=1
"$fluidize" run "$case" -o "$work/good" -q --max-steps 2000 >/dev/null 2>&1
ck="$work/good/checkpoint.h5"
check() {  # check ARRAY INDEX VALUE EXPECTED_TEXT
  "$damage" "$ck" "$work/bad.h5" "$1" "$2" "$3"
  rc=0
  "$fluidize" run "$case" -o "$work/good" -q --restart "$work/bad.h5" --max-steps 2100 >"$work/out" 2>"$work/err" || rc=$?
  [[ $rc -eq 2 ]] || { echo "$1[$2] = $3: expected exit 2, got $rc"; cat "$work/err"; exit 1; }
  grep -q "array '$1' $4" "$work/err" || { echo "$1[$2] = $3: message lacks \"array '$1' $4\""; cat "$work/err"; exit 1; }
  grep -q '"steps": 2000,' "$work/good/summary.json" || { echo "$1[$2] = $3: the directory's run was touched"; exit 1; }
}
check torque 4 nan "holds nan at particle 1"
check angular_momentum 0 inf "holds inf at particle 0"
check quaternion 0 0.5 "holds a quaternion of norm"
check id 1 0 "holds id 0 twice"
check shape 2 7 "holds shape 7 at particle 2"
check history_first_id 0 99999 "names particle id 99999"
echo "damaged checkpoints refused"
