#!/usr/bin/env bash
# An output directory belongs to one run at a time and holds one case's results:
#  - a second run into a directory in use is refused (exit 2, naming the holder), the first
#    ends normally and its outputs are whole;
#  - a fresh run into a directory with an earlier run's results is refused unless --overwrite;
#  - a restart into a directory holding another case's results is refused unless --overwrite;
#  - a temporary left by a killed run is removed.
# Usage: one_run_per_directory.sh FLUIDIZE CASE OTHER_CASE WORKDIR
set -euo pipefail
fluidize=$1 case=$2 other=$3 work=$4
rm -rf "$work" && mkdir -p "$work"
export OMP_NUM_THREADS=1
fail() { echo "$1"; cat "$work/err" 2>/dev/null; exit 1; }
expect() {  # expect RC TEXT COMMAND...: run, check the exit status and a line of stderr
  local want=$1 text=$2 rc=0
  shift 2
  "$@" >"$work/out" 2>"$work/err" || rc=$?
  [[ $rc -eq $want ]] || fail "expected exit $want, got $rc: $*"
  [[ -z "$text" ]] || grep -q -- "$text" "$work/err" || fail "stderr lacks '$text': $*"
}

# Two runs at once: the second is refused while the first holds the directory.
"$fluidize" run "$case" -o "$work/a" -q >"$work/first.out" 2>"$work/first.err" &
first=$!
for _ in $(seq 1 300); do [[ -s "$work/a/.fluidize.lock" ]] && break; sleep 0.05; done
expect 2 "is in use by another run (pid $first" "$fluidize" run "$case" -o "$work/a" -q --max-steps 10
kill -TERM "$first"
rc=0; wait "$first" || rc=$?
[[ $rc -eq 143 ]] || { echo "first run: expected exit 143 after SIGTERM, got $rc"; cat "$work/first.err"; exit 1; }
grep -q '"status": "interrupted_sigterm"' "$work/a/summary.json" || fail "the first run's summary is not its own"
head -1 "$work/a/timeseries.csv" | grep -q '^time,' || fail "timeseries.csv lost its header"
if tr -d '\n' <"$work/a/timeseries.csv" | grep -qP '\x00'; then fail "timeseries.csv holds NUL bytes"; fi

# A fresh run into it: refused, then allowed with --overwrite.
expect 2 "holds an earlier run's results" "$fluidize" run "$case" -o "$work/a" -q --max-steps 10
[[ -f "$work/a/checkpoint.h5" ]] || fail "the refused run touched the results"
echo junk >"$work/a/checkpoint.h5.tmp"
expect 0 "" "$fluidize" run "$case" -o "$work/a" -q --max-steps 10 --overwrite
[[ ! -e "$work/a/checkpoint.h5.tmp" ]] || fail "a stale temporary was left"
grep -q '"steps": 10,' "$work/a/summary.json" || fail "--overwrite did not start a new run"
ls "$work/a"/particles_*.h5 | wc -l | grep -qx 2 || fail "an earlier run's snapshots were kept"

# A restart of this case into a directory of another case: refused; of its own: accepted.
expect 0 "" "$fluidize" run "$other" -o "$work/b" -q --max-steps 10
expect 2 "holds the results of another case file" \
  "$fluidize" run "$case" -o "$work/b" -q --restart "$work/a/checkpoint.h5" --max-steps 20
expect 0 "restarted from" "$fluidize" run "$case" -o "$work/a" -q --restart "$work/a/checkpoint.h5" --max-steps 20
# An output path that is a file: refused naming it.
touch "$work/plain-file"
expect 2 "plain-file" "$fluidize" run "$case" -o "$work/plain-file" -q --max-steps 10
echo "one run per directory ok"
