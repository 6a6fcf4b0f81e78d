#!/usr/bin/env python3
"""Runs the `arm_fmu_dostep` criterion bench several times and tabulates its medians beside the
host reference kernel's (benches/common/host_reference.rs), timed before and after the doStep
benches in the same run.

On a VM shared with other tenants a run can be slowed by a factor of two or three with nothing
running in the guest and no steal time counted; the reference kernel slows by the same factor.
Each row therefore also gives the doStep medians scaled by (quietest reference of the series /
this run's reference), i.e. what the run would have measured with the core as quiet as the
quietest moment of the series. Only the unscaled medians are measurements; the scaled ones show
whether a slow run was a slow step or a busy host.

    python3 tools/dostep_series.py                 # 5 runs of `cargo bench --bench arm_fmu_dostep`
    python3 tools/dostep_series.py --runs 20 --pause 60 --csv target/dostep_series.csv
    python3 tools/dostep_series.py --bin PATH      # a bench binary built before (A/B comparisons)
    python3 tools/dostep_series.py -- --measurement-time 10   # criterion options after `--`

Only the Python standard library is needed.
"""
import argparse
import csv
import datetime
import json
import os
import pathlib
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent
# The target of the doStep median (issue #6), µs.
TARGET_US = 50.0
# A run is quiet when both its reference readings are within this fraction of the series' quickest.
QUIET_SLACK = 0.10
REFERENCE_BEFORE = "host reference: 16 multiply-add chains, before"
REFERENCE_AFTER = "host reference: 16 multiply-add chains, after"
# The doStep benches of benches/arm_fmu_dostep.rs, with the short names of the table.
DOSTEP = [
    ("ArmStiffness fmi2SetReal(y, u) + fmi2DoStep h=0.4ms", "all frames"),
    ("ArmStiffness fmi2SetReal(y, u) + fmi2DoStep h=0.4ms frames 1201-1599", "frames 1201-1599"),
    ("ArmStiffness fmi2SetReal(y, u) + fmi2DoStep h=0.1ms, inputs held 4 steps, frames 1201-1599", "held inputs"),
]


def medians_us(criterion_home: pathlib.Path) -> dict:
    """Criterion's median point estimate of every benchmark under `criterion_home`, in µs, by title."""
    out = {}
    for bench in criterion_home.glob("*/new/benchmark.json"):
        title = json.loads(bench.read_text())["title"]
        estimates = json.loads((bench.parent / "estimates.json").read_text())
        out[title] = estimates["median"]["point_estimate"] / 1000.0
    return out


def run_once(binary, criterion_args, criterion_home: pathlib.Path) -> dict:
    env = dict(os.environ, CRITERION_HOME=str(criterion_home))
    if binary is None:
        cmd = ["cargo", "bench", "-q", "--bench", "arm_fmu_dostep", "--"] + criterion_args
    else:
        cmd = [binary, "--bench"] + criterion_args
    done = subprocess.run(cmd, cwd=ROOT, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if done.returncode != 0:
        sys.exit(f"dostep_series: `{' '.join(cmd)}` failed (exit {done.returncode}):\n{done.stderr[-4000:]}")
    got = medians_us(criterion_home)
    missing = [t for t in [REFERENCE_BEFORE, REFERENCE_AFTER] + [t for t, _ in DOSTEP] if t not in got]
    if missing:
        sys.exit(f"dostep_series: the run wrote no estimates for {missing} under {criterion_home}")
    return got


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--runs", type=int, default=5, help="bench runs (default 5)")
    ap.add_argument("--pause", type=float, default=0.0, help="seconds between runs (default 0)")
    ap.add_argument("--bin", help="a built arm_fmu_dostep bench binary to run instead of `cargo bench`")
    ap.add_argument("--csv", help="also write the rows to this CSV file")
    ap.add_argument("criterion_args", nargs="*", help="options for criterion, after `--`")
    args = ap.parse_args()
    if args.runs < 1:
        ap.error("--runs must be at least 1")
    if args.pause < 0:
        ap.error("--pause must be ≥ 0 s")
    binary = None
    if args.bin is not None:
        binary = str(pathlib.Path(args.bin).resolve())
        if not os.access(binary, os.X_OK):
            ap.error(f"--bin {args.bin}: not an executable file")

    rows = []
    names = [short for _, short in DOSTEP]
    print(f"{'time':8}  {'reference µs':>15}  " + "  ".join(f"{n:>16}" for n in names) + "   (medians, µs)", flush=True)
    with tempfile.TemporaryDirectory(prefix="dostep_series_") as tmp:
        for r in range(args.runs):
            if r and args.pause:
                time.sleep(args.pause)
            start = datetime.datetime.now().strftime("%H:%M:%S")
            home = pathlib.Path(tmp) / f"run{r}"
            got = run_once(binary, args.criterion_args, home)
            row = {
                "time": start,
                "reference_before_us": got[REFERENCE_BEFORE],
                "reference_after_us": got[REFERENCE_AFTER],
            }
            for title, short in DOSTEP:
                row[short] = got[title]
            rows.append(row)
            print(
                f"{start:8}  {row['reference_before_us']:7.1f} {row['reference_after_us']:7.1f}  "
                + "  ".join(f"{row[n]:16.1f}" for n in names),
                flush=True,
            )

    # A run's reference is the quicker of its two readings: the host was at most that busy for
    # part of the run, so the scaled medians err on the slow side (unless the doStep benches ran
    # quieter than both readings).
    def reference(row):
        return min(row["reference_before_us"], row["reference_after_us"])

    quiet = min(reference(row) for row in rows)
    print(f"\nscaled to the quietest reference of the series ({quiet:.1f} µs):")
    for row in rows:
        row["host_factor"] = max(row["reference_before_us"], row["reference_after_us"]) / quiet
        for n in names:
            row[f"{n} scaled"] = row[n] * quiet / reference(row)
        print(f"{row['time']:8}  host ×{row['host_factor']:4.2f}  " + "  ".join(f"{row[n + ' scaled']:16.1f}" for n in names))
    # Quiet runs: both readings within QUIET_SLACK of the quietest. Their medians are measured, not scaled.
    quiet_rows = [row for row in rows if row["host_factor"] <= 1.0 + QUIET_SLACK]
    for label, subset in [("all runs", rows), (f"quiet runs (both references within {QUIET_SLACK:.0%} of the quietest)", quiet_rows)]:
        print(f"\n{label}: {len(subset)}")
        for n in names:
            values = sorted(row[n] for row in subset)
            if values:
                under = sum(v < TARGET_US for v in values)
                print(f"{n:>16}: medians {values[0]:.1f}–{values[-1]:.1f} µs, {under} of {len(values)} under {TARGET_US:.0f} µs")
    if args.csv:
        path = pathlib.Path(args.csv)
        path.parent.mkdir(parents=True, exist_ok=True)
        with path.open("w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
            w.writeheader()
            w.writerows(rows)
        print(f"wrote {path}")


if __name__ == "__main__":
    main()
