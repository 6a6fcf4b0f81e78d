"""tools/dostep_series.py over the real `arm_fmu_dostep` bench binary (built by the test command's
`cargo bench --no-run`), with criterion told to take short samples."""
import csv
import json
import subprocess
import sys

import pytest

from conftest import ROOT

TOOL = ROOT / "tools" / "dostep_series.py"
SHORT = ["--", "--warm-up-time", "0.2", "--measurement-time", "0.5", "--sample-size", "10"]
DOSTEP = ["all frames", "frames 1201-1599", "held inputs"]


@pytest.fixture(scope="module")
def bench_binary():
    """The bench executable as cargo reports it (`--no-run` builds nothing when it is current)."""
    done = subprocess.run(
        ["cargo", "bench", "-q", "--bench", "arm_fmu_dostep", "--no-run", "--message-format=json"],
        cwd=ROOT, capture_output=True, text=True, check=True,
    )
    for line in done.stdout.splitlines():
        msg = json.loads(line)
        if msg.get("reason") == "compiler-artifact" and msg["target"]["name"] == "arm_fmu_dostep" and msg.get("executable"):
            return msg["executable"]
    pytest.fail("cargo reported no arm_fmu_dostep bench executable")


def test_a_series_tabulates_every_dostep_median_beside_the_four_host_reference_readings(bench_binary, tmp_path):
    out = tmp_path / "series.csv"
    done = subprocess.run(
        [sys.executable, str(TOOL), "--runs", "2", "--bin", bench_binary, "--csv", str(out)] + SHORT,
        cwd=ROOT, capture_output=True, text=True,
    )
    assert done.returncode == 0, done.stderr
    rows = list(csv.DictReader(out.open()))
    assert len(rows) == 2
    for r in rows:
        assert list(r) == ["time"] + [f"reference_{n}_us" for n in range(4)] + DOSTEP
        for n in range(4):
            # 100 000 iterations of 16 chains: well above 10 µs, well below a second.
            assert 10.0 < float(r[f"reference_{n}_us"]) < 1e6, r
        for name in DOSTEP:
            # A doStep runs the whole estimator: microseconds, not nanoseconds or seconds.
            assert 1.0 < float(r[name]) < 1e5, (name, r)
    for name in DOSTEP:
        assert f"{name:>16}: medians " in done.stdout, done.stdout
    assert "quiet benches (both readings around them within 10% of the baseline)" in done.stdout


def test_each_bench_is_scaled_and_judged_quiet_by_the_two_readings_around_it():
    sys.path.insert(0, str(TOOL.parent))
    try:
        import dostep_series as ds
    finally:
        sys.path.pop(0)
    names = ["a", "b", "c"]
    cols = [f"r{n}" for n in range(4)]
    rows = [
        # The quickest reading of the series is 100 µs (row 0, reading 1).
        {"time": "t0", "r0": 105.0, "r1": 100.0, "r2": 250.0, "r3": 110.0, "a": 40.0, "b": 90.0, "c": 60.0},
        {"time": "t1", "r0": 300.0, "r1": 200.0, "r2": 109.0, "r3": 111.0, "a": 120.0, "b": 70.0, "c": 45.0},
    ]
    assessed, quickest = ds.assess(rows, names, cols)
    assert quickest == 100.0
    # Bench i lies between readings i and i + 1, scaled by the quicker of the two.
    assert assessed[0]["a"] == (40.0 * 100.0 / 100.0, True)
    assert assessed[0]["b"] == (90.0 * 100.0 / 100.0, False)  # 250 µs after it
    assert assessed[0]["c"] == (60.0 * 100.0 / 110.0, False)  # 250 µs before it
    assert assessed[1]["a"] == (120.0 * 100.0 / 200.0, False)
    assert assessed[1]["b"] == (70.0 * 100.0 / 109.0, False)  # 200 µs before it
    assert assessed[1]["c"] == (45.0 * 100.0 / 109.0, False)  # 111 µs: 11 % slower than the quickest
    lines = ds.summary(rows, names, cols)
    assert "scaled to the baseline, the quickest reading of the series (100.0 µs; q: quiet):" in lines
    quiet_at = lines.index("quiet benches (both readings around them within 10% of the baseline):")
    assert lines[quiet_at + 1 :] == ["               a: medians 40.0–40.0 µs, 1 of 1 under 50 µs", "               b: none", "               c: none"]
    assert "               c: medians 45.0–60.0 µs, 1 of 2 under 50 µs" in lines[:quiet_at]
    # An idle reading quicker than every reading of the series becomes the baseline: at 90 µs
    # nothing is within 10 % (99 µs), and row 1's last bench scales by 90 / 109.
    assessed, baseline = ds.assess(rows, names, cols, idle=90.0)
    assert baseline == 90.0
    assert not any(quiet for cells in assessed for _, quiet in cells.values())
    assert assessed[1]["c"] == (45.0 * 90.0 / 109.0, False)
    assert "scaled to the baseline, the idle reading given (90.0 µs; q: quiet):" in ds.summary(rows, names, cols, 90.0)
    # A slower one does not replace the series' own quickest.
    assert ds.assess(rows, names, cols, idle=150.0) == ds.assess(rows, names, cols)


def test_a_failing_bench_run_stops_the_series_with_its_command_and_exit_code(tmp_path):
    failing = tmp_path / "failing_bench"
    failing.write_text("#!/bin/sh\necho 'no such frame' >&2\nexit 3\n")
    failing.chmod(0o755)
    done = subprocess.run([sys.executable, str(TOOL), "--runs", "1", "--bin", str(failing)], cwd=ROOT, capture_output=True, text=True)
    assert done.returncode != 0
    assert f"`{failing} --bench` failed (exit 3)" in done.stderr
    assert "no such frame" in done.stderr


@pytest.mark.parametrize(
    "args, message",
    [
        (["--runs", "0"], "--runs must be at least 1"),
        (["--pause", "-1"], "--pause must be ≥ 0 s"),
        (["--bin", "/nonexistent/bench"], "--bin /nonexistent/bench: not an executable file"),
        (["--idle-reference-us", "0"], "--idle-reference-us must be a positive number of µs, got 0.0"),
        (["--idle-reference-us", "nan"], "--idle-reference-us must be a positive number of µs, got nan"),
    ],
)
def test_bad_options_are_refused_by_name(args, message):
    done = subprocess.run([sys.executable, str(TOOL)] + args, cwd=ROOT, capture_output=True, text=True)
    assert done.returncode == 2
    assert message in done.stderr
