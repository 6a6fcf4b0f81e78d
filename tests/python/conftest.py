"""Shared fixtures for the Python (pytest + fmpy) tests."""
import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMU_DIR = ROOT / "target" / "fmu"
SHARED = ROOT.parent / "shared"


@pytest.fixture(scope="session")
def shared_dir():
    """../shared beside the clone; required under CI=true, else the test is skipped."""
    if SHARED.is_dir():
        return SHARED
    if os.environ.get("CI") == "true":
        pytest.fail(f"../shared missing at {SHARED} but CI=true")
    pytest.skip(f"../shared not found at {SHARED}")


def fmu_path(name):
    """Path of a built FMU; the test command builds them before pytest runs."""
    p = FMU_DIR / name
    if not p.is_file():
        pytest.fail(f"{p} is missing: run `cargo run --release -p fmu_build` first")
    return p
