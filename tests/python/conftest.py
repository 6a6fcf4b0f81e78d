"""Shared fixtures for the Python (pytest + fmpy) tests."""
import atexit
import pathlib
import shutil
import subprocess
import tempfile

import pytest
from fmpy import extract

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMU_DIR = ROOT / "target" / "fmu"
ARMSTIFF = ROOT / "target" / "release" / "armstiff"


def fmu_path(name):
    """Path of a built FMU; the test command builds them before pytest runs."""
    p = FMU_DIR / name
    if not p.is_file():
        pytest.fail(f"{p} is missing: run `cargo run --release -p fmu_build` first")
    return p


# fmpy's extract() makes a new temporary directory per call and never removes it (megabytes per
# FMU); the suite extracts hundreds of times, so every extraction goes under one directory
# that is removed when the test process exits (the shared libraries stay mapped until then).
_EXTRACT_ROOT = tempfile.mkdtemp(prefix="armstiff_pytest_fmus_")
atexit.register(shutil.rmtree, _EXTRACT_ROOT, True)


def extract_fmu(path):
    """Unzips an FMU into a fresh directory that is deleted at the end of the test run."""
    return extract(str(path), unzipdir=tempfile.mkdtemp(dir=_EXTRACT_ROOT))


@pytest.fixture(scope="module")
def armstiff_exe():
    """The release `armstiff` binary, built if it is not there."""
    if not ARMSTIFF.is_file():
        subprocess.run(["cargo", "build", "--release", "-q", "--bin", "armstiff"], cwd=ROOT, check=True)
    return ARMSTIFF
