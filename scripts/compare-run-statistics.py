#!/usr/bin/env python3
"""Time averages of two runs of one case compared: a GPU run against the CPU run, whose
trajectories part (their math libraries round differently) while their statistics must not.

    compare-run-statistics.py RUN_DIR REFERENCE_RUN_DIR [--from-fraction 0.5]

Averages each column below over the rows from that fraction of the run's time to its end and
prints a table; exits 1 if one differs from the reference by more than its tolerance, 2 if the
runs cannot be compared. Standard library only (the GPU node has no numpy).
"""
import argparse
import csv
import sys

# column: (tolerance, relative?): twice the largest difference between three CPU runs of
# examples/device-check/fluidized.yaml with insertion seeds 24, 25 and 26 (docs/gpu.md).
TOLERANCES = {
    "pressure_drop": (0.06, True),
    "bed_height": (0.15, True),
    "bed_porosity": (0.07, True),
    "mean_coordination": (0.15, False),
    "gas_force_z": (0.06, True),
}


def averages(run_dir, from_fraction):
    path = run_dir + "/timeseries.csv"
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        sys.exit(f"compare-run-statistics: {path}: {e.strerror}")
    if len(rows) < 4:
        sys.exit(f"compare-run-statistics: {path}: {len(rows)} rows, too few to average")
    end = float(rows[-1]["time"])
    window = [r for r in rows if float(r["time"]) >= from_fraction * end]
    out = {}
    for column in TOLERANCES:
        if column not in rows[0]:
            sys.exit(f"compare-run-statistics: {path}: no column '{column}' (a run with gas expected)")
        out[column] = sum(float(r[column]) for r in window) / len(window)
    return out, end, len(window)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run")
    parser.add_argument("reference")
    parser.add_argument("--from-fraction", type=float, default=0.5)
    args = parser.parse_args()
    if not 0 <= args.from_fraction < 1:
        sys.exit("compare-run-statistics: --from-fraction must be in [0, 1)")
    run, run_end, n_run = averages(args.run, args.from_fraction)
    ref, ref_end, n_ref = averages(args.reference, args.from_fraction)
    if abs(run_end - ref_end) > 1e-6 * max(abs(ref_end), 1e-30):
        sys.exit(f"compare-run-statistics: the runs end at {run_end} s and {ref_end} s: the same case to its end expected")
    print(f"averages over t >= {args.from_fraction:g} x {ref_end:g} s ({n_run} and {n_ref} rows)\n")
    print("| column | run | reference | difference | tolerance | |")
    print("|---|---|---|---|---|---|")
    failed = False
    for column, (tol, relative) in TOLERANCES.items():
        a, b = run[column], ref[column]
        diff = abs(a - b) / abs(b) if relative and b != 0 else abs(a - b)
        ok = diff <= tol
        failed |= not ok
        unit = " (relative)" if relative else ""
        print(f"| {column} | {a:.6g} | {b:.6g} | {diff:.3g}{unit} | {tol:g} | {'ok' if ok else 'BEYOND'} |")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
