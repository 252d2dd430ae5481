#!/usr/bin/env bash
# `fluidize forces`: one evaluation of a checkpoint's state is the same bits on one thread and
# on two (tolerance 0); it differs from the run's own last forces, which used the mid-step
# velocities in the damping (exit 1, named); a checkpoint of another case, or one whose contacts
# its rebuilt pair list does not hold, is refused (exit 2).
set -euo pipefail
fz=$1 damage=$2 case=$3 other_case=$4 work=$5
rm -rf "$work" && mkdir -p "$work"
OMP_NUM_THREADS=2 "$fz" run "$case" -o "$work/run" --max-steps 1500 -q
state="$work/run/checkpoint.h5"
OMP_NUM_THREADS=2 "$fz" forces "$case" "$state" -o "$work/two.h5" >"$work/two.txt"
grep -q "forces: 300 particles" "$work/two.txt"
OMP_NUM_THREADS=1 "$fz" forces "$case" "$state" -o "$work/one.h5" --compare "$work/two.h5" --tolerance 0 >"$work/one.txt"
grep -q "agree with .* within --tolerance 0" "$work/one.txt"
grep -q "^| force | [0-9.e+-]* N | 0 |" "$work/one.txt"

rc=0
"$fz" forces "$case" "$state" -o "$work/again.h5" --compare "$state" >"$work/differ.txt" || rc=$?
[[ $rc -eq 1 ]] || { echo "expected exit 1 against the run's own forces, got $rc"; cat "$work/differ.txt"; exit 1; }
grep -q "DIFFER from .* beyond --tolerance 1e-09" "$work/differ.txt"

rc=0
"$fz" forces "$other_case" "$state" -o "$work/other.h5" 2>"$work/other.txt" || rc=$?
[[ $rc -eq 2 ]] || { echo "expected exit 2 for another case's checkpoint, got $rc"; exit 1; }
grep -q "written for a different case file" "$work/other.txt"
[[ ! -e "$work/other.h5" ]]

# A contact with a particle that is no candidate partner (ids 0 and 299 of the packing).
"$damage" "$state" "$work/stray_contact.h5" history_second_id 0 299
rc=0
"$fz" forces "$case" "$work/stray_contact.h5" -o "$work/stray.h5" 2>"$work/stray.txt" || rc=$?
[[ $rc -eq 2 ]] || { echo "expected exit 2 for a contact not in the pair list, got $rc"; cat "$work/stray.txt"; exit 1; }
grep -q "stray_contact.h5: restart: 1 contacts of the checkpoint are not in the rebuilt pair list" "$work/stray.txt"
[[ ! -e "$work/stray.h5" ]]
echo "forces_compare: ok"
