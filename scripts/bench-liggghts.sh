#!/usr/bin/env bash
# Side-by-side benchmark: Debian's LIGGGHTS 3.8 against `fluidize bench --alpha 1` on the same
# settled bed of spheres (the seed's 60 x 6 x 480 d_p box, periodic in y, walls in x and at the
# floor, d_p = 1 mm, Table 2 material, mu_r = 0.01 d_p), with 1 and 2 MPI ranks / OpenMP threads,
# measured in the same run because the shared machines are noisy. Prints one markdown table.
#   scripts/bench-liggghts.sh [--particles N] [--steps S] [--settle-time T] [--dt DT|fluidize]
#                             [--rolling cdt|off] [--bed-dir DIR]
# Defaults: 3000 particles (as in BENCHMARKS.md; the issue's figure is 18000), 2000 measured steps,
# 0.08 s of pouring, dt = the step `fluidize bench` itself uses for this bed, rolling friction cdt,
# beds cached in /tmp/beds. Logs and the generated LIGGGHTS inputs stay in a /tmp/bench-liggghts.* dir.
# --dt and --rolling change the LIGGGHTS side only: `fluidize bench` has no such options and always
# runs its own dt and mu_r = 0.01 d_p (--dt 5e-6 gives the issue's LIGGGHTS setting).
source "$(dirname "$0")/common.sh"

particles=3000
steps=2000
settle_time=0.08
dt=fluidize
rolling=cdt
bed_dir=/tmp/beds
usage() { sed -n '6,7s/^# \{0,1\}//p' "$0" >&2; exit 2; }
while (($#)); do
  case $1 in
    --particles) particles=${2:?}; shift 2 ;;
    --steps) steps=${2:?}; shift 2 ;;
    --settle-time) settle_time=${2:?}; shift 2 ;;
    --dt) dt=${2:?}; shift 2 ;;
    --rolling) rolling=${2:?}; shift 2 ;;
    --bed-dir) bed_dir=${2:?}; shift 2 ;;
    -h|--help) usage ;;
    *) echo "bench-liggghts: unknown option '$1'" >&2; usage ;;
  esac
done
[[ $particles =~ ^[0-9]+$ && $particles -ge 100 ]] || { echo "bench-liggghts: --particles must be an integer >= 100 (fluidize bench's minimum)" >&2; exit 2; }
[[ $steps =~ ^[0-9]+$ && $steps -ge 1 ]] || { echo "bench-liggghts: --steps must be a positive integer" >&2; exit 2; }
[[ $settle_time =~ ^[0-9.eE+-]+$ ]] || { echo "bench-liggghts: --settle-time must be a number of seconds" >&2; exit 2; }
[[ $rolling == cdt || $rolling == off ]] || { echo "bench-liggghts: --rolling must be cdt or off" >&2; exit 2; }

fluidize=build/openmp/apps/fluidize
[[ -x $fluidize ]] || { echo "bench-liggghts: $fluidize is missing; build it first (cmake --preset openmp && cmake --build --preset openmp)" >&2; exit 1; }

# --- LIGGGHTS and an MPI launcher from Debian, only when missing (as scripts/install-deps.sh does).
# --no-install-recommends: the package recommends paraview, which a benchmark does not need.
install_missing_packages bench-liggghts liggghts openmpi-bin
liggghts=$(command -v liggghts || true)
[[ -n $liggghts ]] || { echo "bench-liggghts: no liggghts binary on PATH after installing (see dpkg -L liggghts)" >&2; exit 1; }
version=$("$liggghts" -h 2>/dev/null | sed -n 's/.*LIGGGHTS-PUBLIC \([0-9.]*\).*/\1/p' || true)
mpirun=$(command -v mpirun || true)
[[ -n $mpirun ]] || { echo "bench-liggghts: no mpirun on PATH (openmpi-bin)" >&2; exit 1; }
# Open MPI refuses root without these; --oversubscribe because other jobs may hold "slots"; the
# vader single-copy mechanism (CMA) is often blocked in containers and then aborts the run.
export OMPI_MCA_btl_vader_single_copy_mechanism=none
mpi=("$mpirun" --allow-run-as-root --oversubscribe)

# --- The bed and material of apps/command_bench.cpp (docs/model.md section 3, Table 2 of the seed).
d=1e-3 rho=1349.5 E=1e7 nu=0.3 mu_s=0.3 c_n=0.3
# One awk for all the arithmetic, so the numbers are the ones the comments derive.
read -r width thick height ins_lo ins_hi dt_fluidize restitution crf skin settle_steps < <(
  awk -v d=$d -v rho=$rho -v E=$E -v nu=$nu -v cn=$c_n -v n="$particles" -v ts="$settle_time" -v dt_opt="$dt" 'BEGIN {
    pi = atan2(0, -1); r = d / 2
    # Fluidize pours centres uniformly in z from 2 d_p to a top that gives a solid fraction of
    # 0.28 over the 60 x 6 d_p footprint (capped at 470 d_p), x within r of the walls.
    top = 2 * d + n * pi / 6 * d^3 / (0.28 * 60 * d * 6 * d); if (top > 470 * d) top = 470 * d
    # Its time step (core/time_step.cpp, safety factor 0.2, bench sets no dt): 0.2 min(Rayleigh
    # time, Hertz contact time / 5) at the impact speed of a fall from the top of the fill.
    G = E / (2 * (1 + nu)); es = E / (2 * (1 - nu^2)); m = rho * pi / 6 * d^3
    tr = pi * r * sqrt(rho / G) / (0.1631 * nu + 0.8766)
    v = sqrt(2 * 9.81 * top)
    th = 2.868 * (((m / 2)^2 / ((r / 2) * es^2 * v))^0.2)
    dtf = 0.2 * (tr < th / 5 ? tr : th / 5)
    step = (dt_opt == "fluidize") ? dtf : dt_opt + 0
    # Normal damping: Fluidize c_n sqrt(8 m* E* sqrt(R* dn)); LIGGGHTS hertz
    # -2 sqrt(5/6) beta sqrt(2 Y* sqrt(R* dn) m*) with Y* = E* (same E, nu). Equal for
    # beta = -c_n sqrt(6/5); LIGGGHTS takes e with beta = ln e / sqrt(ln^2 e + pi^2).
    beta = -cn * sqrt(6 / 5); e = exp(beta * pi / sqrt(1 - beta^2))
    # Rolling: Fluidize M_r = mu_r |f_n| with mu_r = 0.01 d_p; LIGGGHTS cdt = coeff |f_n| R*, and
    # R* = r/2 between equal spheres.
    crf = 0.01 * d / (r / 2)
    printf "%.10g %.10g %.10g %.10g %.10g %.10g %.10g %.10g %.10g %d\n", 60 * d, 6 * d, 480 * d,
      2 * d - r, top + r, dtf, e, crf, 0.1 * d, int(ts / step + 0.5)
  }')
[[ $dt == fluidize ]] && dt=$dt_fluidize
[[ $dt =~ ^[0-9.eE+-]+$ ]] || { echo "bench-liggghts: --dt must be a number of seconds or 'fluidize'" >&2; exit 2; }

work=$(mktemp -d /tmp/bench-liggghts.XXXXXX)
mkdir -p "$bed_dir"
echo "bench-liggghts: N = $particles, $steps measured steps, dt = $dt s (fluidize bench: $dt_fluidize s), rolling $rolling; logs in $work" >&2

# --- LIGGGHTS inputs. Contact model: Hertz normal with the force clipped at zero (limitForce on,
# as Fluidize clips f_n), tangential history (linear Mindlin spring 8 G* sqrt(R* dn) with a Coulomb
# cap: the tangent of Fluidize's Mindlin-Deresiewicz law at zero slip), rolling friction cdt.
if [[ $rolling == cdt ]]; then
  rolling_kw="rolling_friction cdt"
  rolling_prop="fix m5 all property/global coefficientRollingFriction peratomtypepair 1 $crf"
else
  rolling_kw="" rolling_prop=""
fi
# (fix wall/gran takes its model settings, limitForce here, after the primitive.)
common_setup() {  # the material, contact law, walls and integrator (not kept in a restart file)
  cat <<EOF
neighbor        $skin bin
neigh_modify    delay 0
fix m1 all property/global youngsModulus peratomtype $E
fix m2 all property/global poissonsRatio peratomtype $nu
fix m3 all property/global coefficientRestitution peratomtypepair 1 $restitution
fix m4 all property/global coefficientFriction peratomtypepair 1 $mu_s
$rolling_prop
pair_style gran model hertz tangential history $rolling_kw limitForce on
pair_coeff * *
timestep $dt
fix xlo all wall/gran model hertz tangential history $rolling_kw primitive type 1 xplane 0.0 limitForce on
fix xhi all wall/gran model hertz tangential history $rolling_kw primitive type 1 xplane $width limitForce on
fix zlo all wall/gran model hertz tangential history $rolling_kw primitive type 1 zplane 0.0 limitForce on
fix gravi all gravity 9.81 vector 0.0 0.0 -1.0
fix integr all nve/sphere
compute rke all erotate/sphere
thermo_style custom step atoms ke c_rke
thermo_modify lost error norm no
thermo 5000
EOF
}

bed=$bed_dir/liggghts-bed-n$particles-t$settle_time-dt$dt-$rolling.restart
{
  echo "# Pours the bed: a random fill at solid fraction 0.28 (as Fluidize), settled for $settle_time s."
  echo "atom_style granular"
  echo "atom_modify map array"
  echo "boundary f p f"
  echo "newton off"
  echo "communicate single vel yes"
  echo "units si"
  echo "processors * 1 1"
  echo "region box block 0 $width 0 $thick 0 $height units box"
  echo "create_box 1 box"
  common_setup
  # all_in yes: whole spheres inside, so centres span [2 d_p, top] like Fluidize's fill.
  echo "region fill block 0 $width 0 $thick $ins_lo $ins_hi units box"
  echo "fix pts all particletemplate/sphere 15485863 atom_type 1 density constant $rho radius constant $(awk -v d=$d 'BEGIN{print d/2}')"
  echo "fix pdd all particledistribution/discrete 32452843 1 pts 1.0"
  echo "fix ins all insert/pack seed 49979687 distributiontemplate pdd insert_every once overlapcheck yes all_in yes particles_in_region $particles region fill ntry_mc 100000"
  echo "run $settle_steps"
  echo "write_restart $bed"
} >"$work/pour.in"

{
  echo "# Measures $steps steps on the settled bed; then counts contacts once (outside the timing)."
  echo "atom_modify map array"
  echo "communicate single vel yes"
  echo "processors * 1 1"
  echo "read_restart $bed"
  echo "newton off"  # not restored from the restart file, and pair gran's history needs it
  common_setup
  echo "compute cn all contact/atom"
  echo "compute cnsum all reduce sum c_cn"
  echo "variable cpp equal c_cnsum/atoms"
  echo "run $steps"
  echo "thermo_style custom step atoms c_cnsum"
  echo "run 0 post no"
  echo "print \"BENCH contacts_per_particle \${cpp}\""
} >"$work/measure.in"

run_liggghts() {  # run_liggghts RANKS INPUT LOG: LIGGGHTS on RANKS ranks, split in x only (the bed
  # is 60 d_p wide but only tens of d_p deep in a 480 d_p tall box: a split in z idles a rank)
  local ranks=$1 input=$2 log=$3
  (cd "$work" && OMP_NUM_THREADS=1 "${mpi[@]}" -np "$ranks" "$liggghts" -in "$input" -log "$log" -nocite >"$log.screen" 2>&1) || {
    echo "bench-liggghts: LIGGGHTS failed on $ranks rank(s) with $input; the end of $log.screen:" >&2
    tail -n 25 "$log.screen" >&2
    exit 1
  }
}

loop_times() {  # loop_times LOG: "X S N" for each "Loop time of X on P procs for S steps with N atoms[, ...]"
  sed -n 's/^Loop time of \([0-9.eE+-]*\) on [0-9]* procs for \([0-9]*\) steps with \([0-9]*\) atoms.*/\1 \2 \3/p' "$1"
}

if [[ ! -f $bed ]]; then
  # Pour with both cores once, so that 1 and 2 ranks measure the same bed (as bench.sh does).
  echo "bench-liggghts: pouring the LIGGGHTS bed, $settle_steps steps (once; cached as $bed)" >&2
  run_liggghts "$(nproc | awk '{print ($1 >= 2) ? 2 : 1}')" pour.in "$work/pour.log"
  inserted=$(loop_times "$work/pour.log" | awk 'END {print $3 + 0}')
  [[ $inserted -eq $particles ]] || { rm -f "$bed"; echo "bench-liggghts: LIGGGHTS inserted $inserted of $particles particles (see $work/pour.log)" >&2; exit 1; }
fi

declare -A rate contacts
for ranks in 1 2; do
  echo "bench-liggghts: LIGGGHTS, $ranks rank(s), $steps steps" >&2
  log=$work/measure-$ranks.log
  run_liggghts "$ranks" measure.in "$log"
  # The measured run alone, no setup: the last run of $steps steps (the contact count is a run 0).
  rate[liggghts$ranks]=$(loop_times "$log" | awk -v s="$steps" '$2 == s {t = $1; n = $3} END {if (t > 0) printf "%.6g", n * s / t}')
  [[ -n ${rate[liggghts$ranks]} ]] || { echo "bench-liggghts: no 'Loop time ... for $steps steps' line in $log" >&2; exit 1; }
  contacts[liggghts$ranks]=$(awk '/^BENCH contacts_per_particle/ {printf "%.2f", $3}' "$log")
done

# --- Fluidize right after, as scripts/bench.sh runs it: bed poured (and cached) with all cores first.
export OMP_PROC_BIND=spread OMP_PLACES=threads
# Its cache key has no settle time: an existing bed keeps the pouring time it was made with.
fluidize_bed=$bed_dir/bed-alpha-1-n$particles-d0.001-A0.h5
[[ -f $fluidize_bed ]] && echo "bench-liggghts: reusing Fluidize's cached bed $fluidize_bed (poured with the settle time of the run that made it)" >&2
fluidize_args=(bench --particles "$particles" --alpha 1 --settle-time "$settle_time" --bed-dir "$bed_dir")
OMP_NUM_THREADS=$(nproc) "$fluidize" "${fluidize_args[@]}" --steps 10 >"$work/fluidize-pour.out" ||
  { echo "bench-liggghts: fluidize bench failed pouring the bed (see $work/fluidize-pour.out)" >&2; exit 1; }
for threads in 1 2; do
  echo "bench-liggghts: Fluidize, $threads thread(s), $steps steps" >&2
  out=$work/fluidize-$threads.out
  OMP_NUM_THREADS=$threads "$fluidize" "${fluidize_args[@]}" --steps "$steps" >"$out" ||
    { echo "bench-liggghts: fluidize bench failed on $threads thread(s) (see $out)" >&2; exit 1; }
  # Its row: | alpha | particles | threads | contacts/particle | candidate pairs | X M | ...
  row=$(tail -n 1 "$out")
  rate[fluidize$threads]=$(awk -F'|' '{split($7, a, " "); printf "%.6g", a[1] * (a[2] == "M" ? 1e6 : 1)}' <<<"$row")
  contacts[fluidize$threads]=$(awk -F'|' '{gsub(/ /, "", $5); print $5}' <<<"$row")
  [[ -n ${rate[fluidize$threads]} && ${rate[fluidize$threads]} != 0 ]] || { echo "bench-liggghts: cannot read the rate from '$row'" >&2; exit 1; }
done

# --- The table: particle-steps/s = N S / wall seconds of the measured steps.
mega() { awk -v x="$1" 'BEGIN {printf "%.3g M", x / 1e6}'; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN {printf "%.2f", a / b}'; }
echo
echo "Same run, $(date -u +%Y-%m-%d), $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores; N = $particles 1 mm spheres,"
echo "$steps measured steps after $settle_time s of pouring. LIGGGHTS: dt = $dt s, rolling friction $rolling;"
echo "Fluidize: its own dt = $dt_fluidize s, mu_r = 0.01 d_p. Shared machine: compare rows of one run only."
echo
echo "| code | ranks/threads | particles | contacts/particle | particle-steps/s | Fluidize/LIGGGHTS |"
echo "|---|---|---|---|---|---|"
for n in 1 2; do
  echo "| LIGGGHTS $version | $n rank(s) | $particles | ${contacts[liggghts$n]:-?} | $(mega "${rate[liggghts$n]}") | |"
done
for n in 1 2; do
  echo "| Fluidize (OpenMP) | $n thread(s) | $particles | ${contacts[fluidize$n]} | $(mega "${rate[fluidize$n]}") | $(ratio "${rate[fluidize$n]}" "${rate[liggghts$n]}") |"
done
