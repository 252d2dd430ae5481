#!/usr/bin/env bash
# A run whose disk fills up (a tmpfs sized to hold the first checkpoint and not much more; without
# root, a directory made read-only mid-run)
# exits 1 naming the file and the system's reason, leaves no temporary behind and does not
# crash, and the last checkpoint it wrote restarts.
# Usage: full_disk.sh FLUIDIZE CASE WORKDIR
set -euo pipefail
fluidize=$1 case=$2 work=$3
rm -rf "$work" && mkdir -p "$work/disk"
export OMP_NUM_THREADS=1
# Snapshots and checkpoints every 0.0005 s (about 175 steps): the disk fills within a few.
sed 's/^output:/output:\n  snapshot_interval: 0.0005\n  checkpoint_interval: 0.0005/' "$case" >"$work/case.yaml"
# The files of the first interval (two snapshots, the checkpoint, the small ones), and half a
# snapshot more: the next snapshot or checkpoint cannot fit.
"$fluidize" run "$work/case.yaml" -o "$work/sizes" -q --max-steps 200 >/dev/null 2>&1
snapshot_kib=$(du -k "$work/sizes/particles_000000.h5" | cut -f1)
disk_kib=$(($(du -sk "$work/sizes" | cut -f1) - snapshot_kib / 2))
mounted=0
if [[ $(id -u) -eq 0 ]] && mount -t tmpfs -o size=${disk_kib}k fluidize-test "$work/disk" 2>/dev/null; then
  mounted=1
  trap 'umount "$work/disk"' EXIT
  reason="No space left on device"
  rc=0
  "$fluidize" run "$work/case.yaml" -o "$work/disk/out" -q --max-steps 3000 >"$work/out" 2>"$work/err" || rc=$?
elif [[ $(id -u) -eq 0 ]]; then
  # Root without mount (a container without the capability): permissions do not stop root, and
  # no other way to fill a disk is at hand.
  echo "skipped: running as root, but a tmpfs cannot be mounted here"
  exit 77
else
  reason="Permission denied"
  "$fluidize" run "$work/case.yaml" -o "$work/disk/out" -q --max-steps 300000 >"$work/out" 2>"$work/err" &
  pid=$!
  for _ in $(seq 1 600); do [[ -f "$work/disk/out/checkpoint.h5" ]] && break; sleep 0.05; done
  chmod a-w "$work/disk/out"
  rc=0; wait "$pid" || rc=$?
  chmod u+w "$work/disk/out"
fi
[[ $rc -eq 1 ]] || { echo "expected exit 1 on a full disk, got $rc"; cat "$work/err"; exit 1; }
grep -q "$reason" "$work/err" || { echo "the error lacks the system's reason '$reason'"; cat "$work/err"; exit 1; }
grep -q "error at step [0-9]*: '.*$work/disk/out/[a-z_0-9.]*'" "$work/err" || { echo "the error names no file"; cat "$work/err"; exit 1; }
if ls "$work/disk/out" | grep -q '\.tmp$'; then echo "temporaries left: $(ls "$work/disk/out")"; exit 1; fi
cp "$work/disk/out/checkpoint.h5" "$work/last.h5"
"$fluidize" run "$work/case.yaml" -o "$work/resumed" -q --restart "$work/last.h5" --max-steps 3000 >"$work/out2" 2>"$work/err2" ||
  { echo "the last checkpoint did not restart"; cat "$work/err2"; exit 1; }
echo "full disk handled (tmpfs: $mounted)"
