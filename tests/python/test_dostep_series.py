"""tools/dostep_series.py over the real `arm_fmu_dostep` bench binary (built by the test command's
`cargo bench --no-run`), with criterion told to take short samples."""
import csv
import json
import math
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


def test_a_series_tabulates_every_dostep_median_beside_the_host_reference_and_scales_by_it(bench_binary, tmp_path):
    out = tmp_path / "series.csv"
    done = subprocess.run(
        [sys.executable, str(TOOL), "--runs", "2", "--bin", bench_binary, "--csv", str(out)] + SHORT,
        cwd=ROOT, capture_output=True, text=True,
    )
    assert done.returncode == 0, done.stderr
    rows = list(csv.DictReader(out.open()))
    assert len(rows) == 2
    quiet = min(min(float(r["reference_before_us"]), float(r["reference_after_us"])) for r in rows)
    for r in rows:
        before, after = float(r["reference_before_us"]), float(r["reference_after_us"])
        # 100 000 iterations of 16 chains: well above a microsecond, well below a second.
        assert 10.0 < before < 1e6 and 10.0 < after < 1e6, r
        reference = min(before, after)
        assert math.isclose(float(r["host_factor"]), max(before, after) / quiet, rel_tol=1e-12)
        for name in DOSTEP:
            median = float(r[name])
            # A doStep runs the whole estimator: microseconds, not nanoseconds or seconds.
            assert 1.0 < median < 1e5, (name, r)
            assert math.isclose(float(r[name + " scaled"]), median * quiet / reference, rel_tol=1e-12), (name, r)
    for name in DOSTEP:
        assert f"{name:>16}: medians " in done.stdout, done.stdout
    assert "quiet runs (both references within 10% of the quietest)" in done.stdout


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
    ],
)
def test_bad_options_are_refused_by_name(args, message):
    done = subprocess.run([sys.executable, str(TOOL)] + args, cwd=ROOT, capture_output=True, text=True)
    assert done.returncode == 2
    assert message in done.stderr
