#!/usr/bin/env bash
# Measures particle-steps/s on settled 18,000-particle beds (alpha 1, 0.5, 2.5) with 1 and 2
# OpenMP threads and adds them to BENCHMARKS.md as a new section at the top. Beds are poured once
# and cached in bench-beds/.
#   scripts/bench.sh [extra fluidize bench options, e.g. --steps 500]
source "$(dirname "$0")/common.sh"
bash scripts/install-deps.sh
build_preset openmp >/dev/null
fluidize=build/openmp/apps/fluidize
export OMP_PROC_BIND=spread OMP_PLACES=threads
# Pour (and cache) the beds with all cores first, so both measurements start from the same beds.
OMP_NUM_THREADS=$(nproc) "$fluidize" bench "$@" --steps 10 >/dev/null
results=()
for threads in 1 2; do
  results+=("$(OMP_NUM_THREADS=$threads "$fluidize" bench "$@" | tail -n +3)")
done
# A new section at the top of BENCHMARKS.md; the earlier sections, with their notes, stay below.
section=$(mktemp)
trap 'rm -f "$section"' EXIT
{
  echo "## $(date -u +%Y-%m-%d): scripts/bench.sh, commit $(git rev-parse --short HEAD)"
  echo
  echo "Machine: $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores; OpenMP backend."
  echo "Beds of the seed's geometry (60 x 6 x 480 d_p, periodic in y, d_p = 1 mm, Table 2 material,"
  echo "mu_r = 0.01 d_p), poured from a dense random fill; options of this run: \`${*:-defaults (18,000 particles)}\`."
  echo "Time split by phase (broad: skin check + list builds; narrow: contact detection + contact law;"
  echo "forces: walls + per-particle gather; integrate: kicks, drift, rotation, shape frames); proven"
  echo "apart: the candidates the spheroid kernel leaves unread (spheres: their kernel tests every one)."
  echo "Timings on a shared machine are noisy: compare numbers from the same run only."
  echo
  echo "| alpha | particles | threads | contacts/particle | candidate pairs | particle-steps/s | broad | narrow | forces | integrate | proven apart |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|"
  printf '%s\n' "${results[@]}"
  echo
} >"$section"
if [[ -f BENCHMARKS.md ]] && head -1 BENCHMARKS.md | grep -q '^# Benchmarks'; then
  { echo "# Benchmarks"; echo; cat "$section"; tail -n +2 BENCHMARKS.md | sed '1{/^$/d}'; } >BENCHMARKS.md.new
else
  { echo "# Benchmarks"; echo; cat "$section"; } >BENCHMARKS.md.new
fi
mv BENCHMARKS.md.new BENCHMARKS.md
cat "$section"
